# Sourced by bootstrap.sh and test.sh: install whatever Debian packages are missing.
set -euo pipefail
OWB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

owb_install_missing() {
  local missing=()
  while read -r pkg; do
    pkg="${pkg%%#*}"; pkg="$(echo "$pkg" | tr -d '[:space:]')"
    [ -z "$pkg" ] && continue
    # "package|command": also satisfied by that command on PATH (npm ships inside NodeSource's
    # nodejs; installing Debian's npm beside it would fight over nodejs).
    if [ "${pkg#*|}" != "$pkg" ]; then
      command -v "${pkg#*|}" >/dev/null 2>&1 && continue
      pkg="${pkg%%|*}"
    fi
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done < "$OWB_ROOT/tools/bootstrap/packages.txt"
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "optiwb: installing missing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

owb_build() {  # $1 = preset
  cd "$OWB_ROOT"
  cmake --preset "$1" >/dev/null
  cmake --build --preset "$1"
}
