#!/usr/bin/env bash
# Fetch and unpack the LAMMPS 4Feb2025 source from Debian's `lammps` source package.
# Usage: tools/fetch-lammps.sh DESTDIR
# The deb-src entry is derived from this machine's own apt configuration (no host names here).
# Only the .orig tarball is needed; it is verified against a pinned SHA-256.
set -euo pipefail
dest=${1:?usage: fetch-lammps.sh DESTDIR}
version=20250204+dfsg.1-2
suite=trixie
tarball=lammps_20250204+dfsg.1.orig.tar.xz
sha256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7
cache=${SPAM_CACHE:-$HOME/.cache/spam}
mkdir -p "$cache"

if [ -f "$dest/src/version.h" ]; then exit 0; fi

if ! echo "$sha256  $cache/$tarball" | sha256sum -c --status 2>/dev/null; then
  # The mirror URI of the first Debian "deb" entry configured on this machine.
  uri=$(sed -n 's/^URIs:[[:space:]]*//p' /etc/apt/sources.list.d/*.sources 2>/dev/null | grep -m1 -v security || true)
  [ -n "$uri" ] || uri=$(awk '$1=="deb" && $0 !~ /security/ {for(i=2;i<=NF;i++) if ($i ~ /:\/\//) {print $i; exit}}' /etc/apt/sources.list 2>/dev/null)
  [ -n "$uri" ] || { echo "fetch-lammps: no Debian mirror found in the apt configuration" >&2; exit 1; }
  keyring=/usr/share/keyrings/debian-archive-keyring.gpg
  list=/etc/apt/sources.list.d/spam-lammps-src.sources
  printf 'Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\nSigned-By: %s\n' "$uri" "$suite" "$keyring" > "$list"
  trap 'rm -f "$list"' EXIT    # used for this download only: leave the system's apt sources as they were
  apt-get update -o Dir::Etc::sourcelist="$list" -o Dir::Etc::sourceparts=- -o APT::Get::List-Cleanup=0 -qq
  # apt-get source cannot unpack this version (its .dsc is missing on the archive), so ask apt
  # for the tarball's URI and let apt's own downloader fetch and verify it.
  src_uri=$(apt-get source --print-uris -qq "lammps=$version" | awk -v f="$tarball" 'index($2, f) == 1 {gsub("\047", "", $1); print $1}')
  [ -n "$src_uri" ] || { echo "fetch-lammps: apt knows no $tarball for lammps=$version" >&2; exit 1; }
  /usr/lib/apt/apt-helper download-file "$src_uri" "$cache/$tarball.part" "SHA256:$sha256"
  mv "$cache/$tarball.part" "$cache/$tarball"
fi
echo "$sha256  $cache/$tarball" | sha256sum -c --status || { echo "fetch-lammps: checksum mismatch for $tarball" >&2; exit 1; }

mkdir -p "$dest"
tar -xJf "$cache/$tarball" -C "$dest" --strip-components=1
echo "fetch-lammps: LAMMPS source in $dest"
