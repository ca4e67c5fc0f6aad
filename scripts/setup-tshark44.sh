#!/usr/bin/env bash
# Fetches Debian 13 (trixie)'s tshark 4.4, whose ITS dissector decodes CPM v2 (TS 103 324), and makes
# it runnable on Debian 12 without installing anything:
#
#   scripts/setup-tshark44.sh [DIR]      DIR defaults to ${XDG_CACHE_HOME:-$HOME/.cache}/cpm/tshark-4.4
#
# 1. a private apt configuration (DIR/apt: its own sources list, state, cache; the system's sources,
#    preferences and dpkg status are not read or changed) fetches trixie's signed index from
#    deb.debian.org, checked with the trixie keys of the installed debian-archive-keyring;
# 2. starting from trixie's tshark, every Depends/Pre-Depends clause is checked against the packages
#    installed on this machine (a renamed trixie library, e.g. libpcap0.8t64, is satisfied by the
#    installed package it Provides, e.g. libpcap0.8, when that one's version is high enough); only
#    the trixie packages whose dependency the installed ones can't satisfy are taken, recursively;
# 3. `apt-get download` fetches them (apt checks each file's hash against the signed index) and
#    `dpkg-deb -x` unpacks them into DIR/root;
# 4. DIR/tshark runs DIR/root/usr/bin/tshark through trixie's own dynamic loader (trixie's libraries
#    need glibc 2.38+, Debian 12 has 2.36; a copy of the loader sits in usr/bin so that Wireshark,
#    which locates its global data, plugin and extcap folders relative to /proc/self/exe, uses the
#    unpacked ones) with the unpacked libraries first, and a private personal configuration folder
#    (DIR/config, WIRESHARK_CONFIG_DIR). `DIR/tshark -G folders` shows the folders.
#
# Idempotent: does nothing when DIR/tshark already reports version 4.4. Meant to run as root in CI;
# as a normal user it works too (DIR must be writable). Exits non-zero with a message on failure.
# CPM_DEBIAN_MIRROR replaces http://deb.debian.org/debian.
set -euo pipefail

prog=setup-tshark44
die() { echo "$prog: error: $*" >&2; exit 1; }
log() { echo "$prog: $*"; }

case "${1:-}" in
  -h|--help) sed -n '2,/^set -euo/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
esac
[ $# -le 1 ] || die "usage: $0 [DIR]"
dir=${1:-${XDG_CACHE_HOME:-$HOME/.cache}/cpm/tshark-4.4}
suite=trixie
mirror=${CPM_DEBIAN_MIRROR:-http://deb.debian.org/debian}
keyring=/usr/share/keyrings/debian-archive-keyring.gpg

# The version's first line, read whole: `tshark -v | head -n1` fails under pipefail when tshark
# writes after head has left (SIGPIPE).
first_line() { local v; v=$("$1" -v 2>/dev/null) || true; printf '%s\n' "${v%%$'\n'*}"; }
is_44() { [ -x "$1" ] && [[ $(first_line "$1") == "TShark (Wireshark) 4.4."* ]]; }

if is_44 "$dir/tshark"; then
  log "already set up, nothing to do: $dir/tshark ($(first_line "$dir/tshark"))"
  exit 0
fi

for tool in apt-get apt-cache dpkg-deb dpkg-query dpkg awk sed grep; do
  command -v "$tool" >/dev/null || die "'$tool' not found (this script needs Debian's apt and dpkg)"
done
[ "$(dpkg --print-architecture)" = amd64 ] || die "only amd64 is supported (this is $(dpkg --print-architecture))"
[ -r "$keyring" ] || die "$keyring missing: install debian-archive-keyring"
[ -e /usr/share/keyrings/debian-archive-$suite-stable.gpg ] \
  || die "the installed debian-archive-keyring does not know $suite's keys; upgrade it (apt-get install debian-archive-keyring)"

start=$SECONDS
mkdir -p "$dir" || die "cannot create $dir"
dir=$(cd "$dir" && pwd)
apt_dir=$dir/apt
mkdir -p "$apt_dir/etc" "$apt_dir/state/lists/partial" "$apt_dir/cache/archives/partial" "$dir/debs"
echo "deb [signed-by=$keyring] $mirror $suite main" >"$apt_dir/etc/sources.list"
: >"$apt_dir/etc/preferences"
: >"$apt_dir/state/status"
apt_opts=(
  -o "Dir::Etc::SourceList=$apt_dir/etc/sources.list"
  -o "Dir::Etc::SourceParts=/dev/null"
  -o "Dir::Etc::Preferences=$apt_dir/etc/preferences"
  -o "Dir::Etc::PreferencesParts=/dev/null"
  -o "Dir::State=$apt_dir/state"
  -o "Dir::State::status=$apt_dir/state/status"
  -o "Dir::Cache=$apt_dir/cache"
  -o "Dir::Cache::pkgcache=$apt_dir/cache/pkgcache.bin"
  -o "Dir::Cache::srcpkgcache=$apt_dir/cache/srcpkgcache.bin"
  -o "APT::Architecture=amd64"
  -o "APT::Architectures::=amd64"
  -o "Acquire::Languages=none"
)
# apt drops to the _apt user for downloads; it cannot enter a root-only $HOME, so download as root
# there instead of printing a warning per file.
if [ "$(id -u)" -eq 0 ]; then apt_opts+=(-o "APT::Sandbox::User=root"); fi

log "fetching the $suite index from $mirror (private apt state in $apt_dir)"
apt-get "${apt_opts[@]}" -q update >"$apt_dir/update.log" 2>&1 || {
  cat "$apt_dir/update.log" >&2; die "apt-get update of $suite failed (is $mirror reachable?)"; }
if grep -Eq '^(W|E): ' "$apt_dir/update.log"; then
  cat "$apt_dir/update.log" >&2; die "apt-get update of $suite reported problems (see above)"
fi

# One line per trixie package: name, version, Depends, Pre-Depends, Provides, separated by \037
# (not a tab: read would merge the tabs around an empty field).
index=$apt_dir/index.tsv
apt-cache "${apt_opts[@]}" dumpavail | awk 'BEGIN { RS = ""; FS = "\n" }
  { p = v = d = pd = pr = ""
    for (i = 1; i <= NF; i++) {
      if ($i ~ /^Package: /) p = substr($i, 10)
      else if ($i ~ /^Version: /) v = substr($i, 10)
      else if ($i ~ /^Depends: /) d = substr($i, 10)
      else if ($i ~ /^Pre-Depends: /) pd = substr($i, 14)
      else if ($i ~ /^Provides: /) pr = substr($i, 11)
    }
    if (p != "") print p "\037" v "\037" d "\037" pd "\037" pr }' >"$index"
grep -q "^tshark"$'\037'"4\.4\." "$index" || die "$suite has no tshark 4.4 (index: $index)"
log "index fetched ($((SECONDS - start)) s)"

declare -A t_ver=() t_deps=() t_prov=()     # trixie: version, "Pre-Depends, Depends", Provides
while IFS=$'\037' read -r p v d pd pr; do
  t_ver[$p]=$v; t_deps[$p]="$pd, $d"; t_prov[$p]=$pr
done <"$index"

# Installed packages (status "installed"): version, and what they provide.
declare -A i_ver=() i_prov=()               # i_prov[name]: ";"-list of provided versions, "*" unversioned
add_provides() { # add_provides ARRAY PROVIDES-FIELD
  local -n map=$1
  local item pname pver
  local IFS=,
  for item in $2; do
    item=${item# }; pname=${item%% *}; pname=${pname%%:*}
    [ -n "$pname" ] || continue
    pver='*'
    if [[ $item =~ \(=\ *([^\)]+)\) ]]; then pver=${BASH_REMATCH[1]% }; fi
    # shellcheck disable=SC2004  # map is a nameref to an associative array, not arithmetic
    map[$pname]+="$pver;"
  done
}
while IFS=$'\037' read -r p v st pr; do
  case $st in *" installed") ;; *) continue ;; esac
  i_ver[$p]=$v
  [ -n "$pr" ] && add_provides i_prov "$pr"
done < <(dpkg-query -W -f='${Package}\t${Version}\t${Status}\t${Provides}\n' | tr '\t' '\037')

version_ok() { # version_ok HAVE [OP WANT]
  [ -z "${2:-}" ] && return 0
  dpkg --compare-versions "$1" "$2" "$3"
}
provided_ok() { # provided_ok ";-LIST" [OP WANT]: does one of these Provides satisfy (op want)?
  local pv
  local IFS=';'
  for pv in $1; do
    [ -z "${2:-}" ] && return 0
    [ "$pv" = '*' ] && continue   # an unversioned Provides can't satisfy a versioned dependency
    version_ok "$pv" "$2" "$3" && return 0
  done
  return 1
}

declare -A chosen=() c_prov=()   # chosen trixie packages -> version; what they provide
order=()
why=()

satisfied() { # satisfied NAME [OP WANT]
  local name=$1 op=${2:-} want=${3:-} item pname
  # by a trixie package already chosen, or what one of them provides
  if [ -n "${chosen[$name]:-}" ] && version_ok "${chosen[$name]}" "$op" "$want"; then return 0; fi
  if [ -n "${c_prov[$name]:-}" ] && provided_ok "${c_prov[$name]}" "$op" "$want"; then return 0; fi
  # by an installed package, or what one provides
  if [ -n "${i_ver[$name]:-}" ] && version_ok "${i_ver[$name]}" "$op" "$want"; then return 0; fi
  if [ -n "${i_prov[$name]:-}" ] && provided_ok "${i_prov[$name]}" "$op" "$want"; then return 0; fi
  # by the installed package a renamed trixie library replaces (libfoo1t64 Provides libfoo1 (= v))
  local IFS=,
  for item in ${t_prov[$name]:-}; do
    item=${item# }; pname=${item%% *}; pname=${pname%%:*}
    if [ -n "${i_ver[$pname]:-}" ] && version_ok "${i_ver[$pname]}" "$op" "$want"; then return 0; fi
  done
  return 1
}

# tshark Depends on wireshark-common for live capture only (dumpcap, extcap helpers, capinfos & co.);
# reading a capture file needs none of it, and its extcap helpers, started by tshark directly rather
# than through the loader, could not even run here (tshark -G plugins would print their errors).
declare -A skipped=([wireshark-common]=1)

resolve() { # resolve PACKAGE REASON: choose a trixie package and what it needs
  local pkg=$1 clause alt name op want found
  [ -n "${chosen[$pkg]:-}" ] && return 0
  if [ -n "${skipped[$pkg]:-}" ]; then skipped[$pkg]="left out ($2)"; return 0; fi
  chosen[$pkg]=${t_ver[$pkg]}
  [ -n "${t_prov[$pkg]}" ] && add_provides c_prov "${t_prov[$pkg]}"
  order+=("$pkg"); why+=("$2")
  local IFS=,
  for clause in ${t_deps[$pkg]}; do
    clause=${clause# }; clause=${clause% }
    [ -z "$clause" ] && continue
    found=
    IFS='|'
    for alt in $clause; do
      alt=${alt# }; alt=${alt% }
      name=${alt%% *}; name=${name%%:*}; op=; want=
      if [[ $alt =~ \((<<|<=|=|>=|>>)\ *([^\)]+)\) ]]; then op=${BASH_REMATCH[1]}; want=${BASH_REMATCH[2]% }; fi
      case $op in '<<') op=lt ;; '<=') op=le ;; '=') op=eq ;; '>=') op=ge ;; '>>') op=gt ;; esac
      if satisfied "$name" "$op" "$want"; then found=1; break; fi
    done
    if [ -z "$found" ]; then
      # take the first alternative trixie has as a real package, else the first provider
      for alt in $clause; do
        alt=${alt# }; name=${alt%% *}; name=${name%%:*}
        if [ -n "${t_ver[$name]:-}" ]; then found=$name; break; fi
        found=$(awk -F'\037' -v n="$name" '$5 ~ ("(^|, )" n "( |,|$)") { print $1; exit }' "$index")
        [ -n "$found" ] && break
      done
      [ -n "$found" ] || { IFS=' '; die "cannot satisfy '$clause' (needed by $pkg) from $suite"; }
      IFS=' '
      resolve "$found" "$pkg: $clause"
    fi
    IFS=,
  done
}

log "resolving what $suite's tshark needs beyond the installed packages"
resolve tshark "requested"
log "${#order[@]} packages from $suite ($((SECONDS - start)) s):"
for i in "${!order[@]}"; do
  printf '  %-24s %-26s (%s)\n' "${order[$i]}" "${chosen[${order[$i]}]}" "${why[$i]}"
done
for p in "${!skipped[@]}"; do
  [ "${skipped[$p]}" = 1 ] || printf '  %-24s %s\n' "$p" "${skipped[$p]}: not needed to read captures"
done

# Download (apt verifies each .deb against the SHA256 of the signed index).
rm -f "$dir"/debs/*.deb
specs=()
for p in "${order[@]}"; do specs+=("$p=${chosen[$p]}"); done
(cd "$dir/debs" && apt-get "${apt_opts[@]}" -q download "${specs[@]}") >"$apt_dir/download.log" 2>&1 || {
  cat "$apt_dir/download.log" >&2; die "apt-get download failed"; }
n=$(find "$dir/debs" -name '*.deb' | wc -l)
[ "$n" -eq "${#order[@]}" ] || die "expected ${#order[@]} .deb files in $dir/debs, found $n"
log "downloaded $(du -sh "$dir/debs" | cut -f1) ($((SECONDS - start)) s); unpacking into $dir/root"

# Unpack into a fresh tree, then swap it in.
rm -rf "$dir/root.new"
mkdir -p "$dir/root.new"
for deb in "$dir"/debs/*.deb; do
  dpkg-deb -x "$deb" "$dir/root.new" || die "dpkg-deb -x $deb failed"
done
rm -rf "$dir/root"
mv "$dir/root.new" "$dir/root"
mkdir -p "$dir/config"

root=$dir/root
multiarch=x86_64-linux-gnu
libpath="\$root/usr/lib/$multiarch:\$root/lib/$multiarch"
[ -x "$root/usr/bin/tshark" ] || die "no usr/bin/tshark in the unpacked packages"
[ -d "$root/usr/lib/$multiarch/wireshark/plugins/4.4" ] \
  || die "no usr/lib/$multiarch/wireshark/plugins/4.4 in the unpacked packages"

# Wireshark finds its global data, plugin and extcap folders relative to the folder of
# /proc/self/exe (usr/bin -> usr/share/wireshark, usr/lib/<multiarch>/wireshark/...), and ignores
# WIRESHARK_DATA_DIR and WIRESHARK_PLUGIN_DIR when run as root. Run through the loader,
# /proc/self/exe is the loader, so a copy of the loader sits in usr/bin beside tshark.
via_loader=
if [ -n "${chosen[libc6]:-}" ]; then
  via_loader=" (through the unpacked glibc's loader)"
  ldso=$root/usr/lib/$multiarch/ld-linux-x86-64.so.2
  [ -x "$ldso" ] || die "no usr/lib/$multiarch/ld-linux-x86-64.so.2 in the unpacked libc6"
  cp "$ldso" "$root/usr/bin/ld-linux-x86-64.so.2"
  launch="exec \"\$root/usr/bin/ld-linux-x86-64.so.2\" --library-path \"$libpath\" \\
  --argv0 \"\$0\" \"\$root/usr/bin/tshark\" \"\$@\""
else
  launch="LD_LIBRARY_PATH=\"$libpath\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}\"
export LD_LIBRARY_PATH
exec \"\$root/usr/bin/tshark\" \"\$@\""
fi
cat >"$dir/tshark" <<EOF
#!/bin/sh
# Debian $suite's tshark ${chosen[tshark]}, unpacked by scripts/setup-tshark44.sh (not installed):
# the unpacked libraries first${via_loader}, Wireshark's global
# folders inside root/ (see tshark -G folders), personal configuration in config/.
here=\$(dirname "\$(readlink -f "\$0")")
root=\$here/root
WIRESHARK_CONFIG_DIR=\$here/config
export WIRESHARK_CONFIG_DIR
$launch
EOF
chmod 755 "$dir/tshark"

is_44 "$dir/tshark" || { "$dir/tshark" -v >&2 || true; die "$dir/tshark does not run as tshark 4.4"; }
log "done in $((SECONDS - start)) s: $dir/tshark"
first_line "$dir/tshark"
