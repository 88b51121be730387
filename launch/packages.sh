# Sourced by the scripts that build: ensure_packages WHO PACKAGE... installs the Debian packages
# that are missing (apt-get, as root or through sudo), saying "WHO: installing ..." first.
ensure_packages() {
    local who=$1 p missing=() sudo=
    shift
    for p in "$@"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -gt 0 ] || return 0
    echo "$who: installing ${missing[*]}" >&2
    [ "$(id -u)" -eq 0 ] || sudo=sudo
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}
