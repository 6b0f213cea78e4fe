#!/usr/bin/env bash
# Makes the Python module of a build importable by Debian's /usr/bin/python3 from any directory,
# without pip: a glossa.pth in its site-packages folder (/usr/local/lib/python3.X/dist-packages)
# names BUILD/tools/python/module, so `import glossa` loads the module that build made (rebuilds
# are picked up as they are). Then checks the import from / .
# Usage: tools/scripts/install-python.sh [BUILD_DIR]   (default build)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); cd "${here%/tools*}"  # the checkout: the folder holding tools/
build=$(cd "${1:-build}" && pwd)
module_dir="$build/tools/python/module"
ls "$module_dir"/glossa*.so >/dev/null 2>&1 || { echo "install-python: no module in $module_dir (build the target glossa_python)" >&2; exit 1; }
site=$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO mkdir -p "$site"
echo "$module_dir" | $SUDO tee "$site/glossa.pth" >/dev/null
(cd / && /usr/bin/python3 -c 'import glossa' ) || { echo "install-python: import glossa failed" >&2; exit 1; }
echo "install-python: $site/glossa.pth -> $module_dir"
