# Sourced by the CLI test scripts: fail MESSAGE ends the test; fresh_dir DIR empties (or makes) its folder.
fail() { echo "FAIL: $*"; exit 1; }
fresh_dir() { rm -rf "$1" && mkdir -p "$1"; }
