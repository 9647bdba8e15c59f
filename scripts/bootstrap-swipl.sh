#!/usr/bin/env bash
# Make a SWI-Prolog >= 9.1.12 available for janus, installing into .venv/swipl
# when the one on PATH is missing or too old.
#
# Usage: scripts/bootstrap-swipl.sh PREFIX
# Prints the path of the swipl binary to use on its last line.
#
# When no suitable swipl is on PATH, the source package of Debian trixie is
# fetched with `apt-get source` through a deb-src entry derived from the
# machine's own apt sources (a private apt configuration: the system's
# sources are not changed), and only the core and the packages this project
# uses are built, into PREFIX.
set -euo pipefail

prefix=${1:?usage: bootstrap-swipl.sh PREFIX}
min_version=90112          # 9.1.12, the first release with janus
suite=${SWIPL_SOURCE_SUITE:-trixie}
log() { printf 'bootstrap-swipl: %s\n' "$*" >&2; }

version_of() {              # prints e.g. 90209 for a swipl binary, or nothing
  "$1" --dump-runtime-variables 2>/dev/null \
    | sed -n 's/^PLVERSION="\([0-9]*\)";$/\1/p'
}

if [ -x "$prefix/bin/swipl" ] && [ "$(version_of "$prefix/bin/swipl")" -ge "$min_version" ] 2>/dev/null; then
  echo "$prefix/bin/swipl"; exit 0
fi
if command -v swipl >/dev/null 2>&1; then
  v=$(version_of "$(command -v swipl)")
  if [ -n "$v" ] && [ "$v" -ge "$min_version" ]; then
    log "using $(command -v swipl) (version $v)"
    command -v swipl; exit 0
  fi
  log "swipl on PATH is version ${v:-unknown}; janus needs 9.1.12 or newer: building one"
fi

if ! command -v apt-get >/dev/null 2>&1; then
  log "no swipl >= 9.1.12 on PATH and no apt-get to fetch its source;"
  log "install SWI-Prolog 9.2 or newer (see README) and run make again"
  exit 1
fi

as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

# Build tools and libraries of the core and the packages we build.
need=(build-essential cmake ninja-build pkg-config dpkg-dev libgmp-dev zlib1g-dev
      libreadline-dev libncurses-dev libssl-dev libarchive-dev libpcre2-dev
      libyaml-dev python3-dev)
missing=()
for p in "${need[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing build dependencies: ${missing[*]}"
  as_root apt-get update -qq
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

work=$(dirname "$prefix")/swipl-build
mkdir -p "$work/apt/lists/partial" "$work/apt/cache/archives/partial"

# A deb-src entry from the machine's own Debian source: same URI and key.
uri="" key=""
for f in /etc/apt/sources.list.d/*.sources; do
  [ -f "$f" ] || continue
  u=$(awk '/^URIs:/{print $2; exit}' "$f")
  case "$u" in *security*|"") continue ;; esac
  if awk '/^Suites:/' "$f" | grep -q -E 'bookworm|trixie|stable'; then
    uri=$u; key=$(awk '/^Signed-By:/{print $2; exit}' "$f"); break
  fi
done
if [ -z "$uri" ] && [ -f /etc/apt/sources.list ]; then
  uri=$(awk '$1=="deb" && $0 !~ /security/ {for(i=2;i<=NF;i++) if ($i ~ /:\/\//) {print $i; exit}}' /etc/apt/sources.list)
fi
[ -n "$uri" ] || { log "found no Debian source in /etc/apt to derive a deb-src entry from"; exit 1; }
opt=""; [ -n "$key" ] && opt="[signed-by=$key] "
printf 'deb-src %s%s %s main\n' "$opt" "$uri" "$suite" > "$work/apt/sources.list"

aptopts=(-o "Dir::Etc::SourceList=$work/apt/sources.list" -o "Dir::Etc::SourceParts=-"
         -o "Dir::State::Lists=$work/apt/lists" -o "Dir::Cache=$work/apt/cache"
         -o "APT::Get::List-Cleanup=0" -o "Debug::NoLocking=1")

cd "$work"
src=$(ls -d swi-prolog[-_]*/ 2>/dev/null | head -n 1 || true)
if [ -z "$src" ]; then
  log "fetching the swi-prolog source package of Debian $suite"
  apt-get "${aptopts[@]}" update -qq >&2
  if apt-get "${aptopts[@]}" source --download-only swi-prolog >&2 \
     && dpkg-source -x swi-prolog_*.dsc >&2; then
    :
  else
    # Some mirrors serve the upstream tarball but not Debian's packaging
    # files; the upstream tarball is all the build needs.  Check it against
    # the SHA256 of the signed Sources index apt has just verified.
    orig=$(ls swi-prolog_*.orig.tar.* 2>/dev/null | head -n 1 || true)
    [ -n "$orig" ] || { log "apt-get source fetched no swi-prolog tarball"; exit 1; }
    want=$(for l in "$work"/apt/lists/*_source_Sources*; do
             /usr/lib/apt/apt-helper cat-file "$l"; done \
           | awk -v f="$orig" '$3 == f && length($1) == 64 && !w {w = $1} END {print w}')
    have=$(sha256sum "$orig" | cut -d' ' -f1)
    if [ -z "$want" ] || [ "$want" != "$have" ]; then
      log "$orig: SHA256 does not match the Sources index; refusing to build it"
      exit 1
    fi
    log "Debian's packaging files were not served; building the verified $orig"
    tar xf "$orig"
  fi
  src=$(ls -d swi-prolog[-_]*/ swipl-*/ 2>/dev/null | head -n 1 || true)
fi
src=${src%/}
log "building $src into $prefix (core, clib, plunit, pldoc, swipy and friends)"

mkdir -p "$src/build"
cd "$src/build"
jobs=$(nproc 2>/dev/null || echo 2)
cmake -G Ninja .. \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DSWIPL_PACKAGES_X=OFF -DSWIPL_PACKAGES_JAVA=OFF -DSWIPL_PACKAGES_ODBC=OFF \
  -DSWIPL_PACKAGES_QT=OFF -DSWIPL_PACKAGES_BDB=OFF -DSWIPL_PACKAGES_PCRE=OFF \
  -DSWIPL_PACKAGES_ARCHIVE=OFF -DSWIPL_PACKAGES_YAML=OFF -DSWIPL_PACKAGES_TERM=ON \
  -DINSTALL_DOCUMENTATION=OFF -DBUILD_TESTING=OFF -DSWIPL_SHARED_LIB=ON \
  -DSWIPL_PACKAGE_LIST="clib;plunit;swipy;readline;zlib;sgml;http;pldoc;nlp" \
  >&2
ninja -j "$jobs" >&2
ninja install >&2
"$prefix/bin/swipl" --version >&2
echo "$prefix/bin/swipl"
