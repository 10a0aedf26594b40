# SUMO networks are built from plain-XML sources with netconvert (see nets/README.md).
