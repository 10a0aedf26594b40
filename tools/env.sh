# Sourced by tools/setup.sh, test.sh and demo.sh: what a fresh machine lacks besides
# packages. Needs $root (the checkout) and $build_dir set by the caller.
# SUMO's Python tools and CMake config (Debian's sumo and sumo-tools).
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
# Reports carry ², κ, θ: a UTF-8 locale (C.UTF-8 ships with every Debian libc) unless
# the user has one already.
if [ "$(locale charmap 2>/dev/null)" != "UTF-8" ]; then
  export LC_ALL=C.UTF-8
fi
# Matplotlib keeps its font cache in $HOME/.config/matplotlib; without a writable HOME it
# warns and rebuilds the cache in every process. Keep it next to the build instead.
if [ -z "${MPLCONFIGDIR:-}" ] && { [ -z "${HOME:-}" ] || [ ! -d "$HOME" ] || [ ! -w "$HOME" ]; }; then
  export MPLCONFIGDIR=$build_dir/matplotlib
  mkdir -p "$MPLCONFIGDIR"
fi
