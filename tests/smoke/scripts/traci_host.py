"""What the TraCI tests share: whether this machine resolves "localhost", the name that
libtraci's Simulation::start and Debian's traci connect to (a bare chroot without
/etc/hosts does not), and the skip line ctest's SKIP_REGULAR_EXPRESSION matches."""
import socket
import sys


def skip_unless_localhost_resolves():
    try:
        socket.getaddrinfo("localhost", 0)
    except OSError:
        print("SKIP: localhost does not resolve on this machine (TraCI connects to it)")
        sys.exit(0)
