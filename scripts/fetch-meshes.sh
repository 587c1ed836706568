#!/bin/sh
# Obtains the public meshes listed in meshes.tsv from their Debian packages and caches them.
#
#   scripts/fetch-meshes.sh [MESHES_TSV ...]
#
# The tables default to the repository's benchmarks/meshes.tsv and the
# repository's benchmarks/meshes-hard.tsv (thin parts, deep concavities, genus > 0). Each row
# names a Debian package and a path inside it; a path "ARCHIVE:MEMBER" is a member of a tarball
# inside the package. The script downloads each package once (apt-get download, no root needed),
# unpacks it with dpkg -x in a temporary directory, extracts the mesh, checks its sha256 against
# the table and stores it as NAME.EXT in the cache directory:
#   $OSVP_MESH_CACHE, else ${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes
# Meshes already present with the right hash are skipped, so running it again does nothing.
# On success it prints the cache directory as its last line; on any failure it exits non-zero
# without leaving a partial or unchecked mesh in the cache.
set -eu

repo_root=$(cd "$(dirname "$0")/.." && pwd)
if [ "$#" -eq 0 ]; then
  set -- "$repo_root/benchmarks/meshes.tsv" "$repo_root/benchmarks/meshes-hard.tsv"
fi
cache=${OSVP_MESH_CACHE:-"${XDG_CACHE_HOME:-$HOME/.cache}/osvp/meshes"}

fail() {
  echo "fetch-meshes: $*" >&2
  exit 1
}

for table in "$@"; do
  [ -r "$table" ] || fail "$table: cannot read the mesh table"
done
for tool in apt-get dpkg tar sha256sum awk; do
  command -v "$tool" >/dev/null 2>&1 || fail "$tool is required"
done
mkdir -p "$cache" || fail "$cache: cannot create the cache directory"

work=$(mktemp -d "${TMPDIR:-/tmp}/osvp-meshes.XXXXXX")
trap 'rm -rf "$work"' EXIT INT TERM

hash_of() { sha256sum "$1" | awk '{print $1}'; }

# Unpacks PACKAGE into $work/PACKAGE once and prints that directory.
unpack_package() {
  dir="$work/$1"
  if [ ! -d "$dir" ]; then
    mkdir -p "$work/debs/$1"
    (cd "$work/debs/$1" && apt-get download "$1" >/dev/null 2>"$work/apt.log") ||
      fail "$1: apt-get download failed: $(tail -n 1 "$work/apt.log")"
    deb=$(ls "$work/debs/$1"/*.deb 2>/dev/null | head -n 1)
    [ -n "$deb" ] || fail "$1: apt-get download produced no .deb"
    mkdir -p "$dir"
    dpkg -x "$deb" "$dir" || fail "$1: dpkg -x failed"
  fi
  echo "$dir"
}

fetched=0
kept=0
for table in "$@"; do
  line_number=0
  while IFS="$(printf '\t')" read -r name package path sha256 notes || [ -n "${name:-}" ]; do
    line_number=$((line_number + 1))
    [ "$line_number" -eq 1 ] && continue  # header
    [ -n "$name" ] || continue
    [ -n "$package" ] && [ -n "$path" ] && [ -n "$sha256" ] ||
      fail "$table:$line_number: expected name, package, path and sha256"
    member=${path#*:}
    extension=${member##*.}
    target="$cache/$name.$extension"
    if [ -f "$target" ] && [ "$(hash_of "$target")" = "$sha256" ]; then
      kept=$((kept + 1))
      continue
    fi
    root=$(unpack_package "$package")
    case "$path" in
      *:*)
        archive="$root/${path%%:*}"
        [ -f "$archive" ] || fail "$table:$line_number: $package has no ${path%%:*}"
        mkdir -p "$work/extract/$name"
        tar -xf "$archive" -C "$work/extract/$name" "$member" 2>"$work/tar.log" ||
          fail "$table:$line_number: $member is not in ${path%%:*}: $(tail -n 1 "$work/tar.log")"
        source="$work/extract/$name/$member"
        ;;
      *)
        source="$root/$path"
        ;;
    esac
    [ -f "$source" ] || fail "$table:$line_number: $package has no $path"
    actual=$(hash_of "$source")
    [ "$actual" = "$sha256" ] || fail "$table:$line_number: $name has sha256 $actual, expected $sha256"
    cp "$source" "$target.tmp.$$" && mv "$target.tmp.$$" "$target" || fail "$target: cannot write"
    fetched=$((fetched + 1))
  done <"$table"
done

echo "fetch-meshes: $fetched fetched, $kept already cached" >&2
echo "$cache"
