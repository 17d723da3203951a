#!/bin/sh
# Fetches CGAL's demo meshes (Debian package libcgal-demo, CC0 unless a file
# says otherwise) into the cache directory given as $1, once.
set -eu
cache="$1"
meshes="$cache/data/meshes"
if [ -f "$meshes/.complete" ]; then
  exit 0
fi
mkdir -p "$cache"
work=$(mktemp -d "$cache/fetch.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
# apt downloads as user _apt, which cannot write to every directory.
chmod 777 "$work"
if ! apt-get download libcgal-demo >download.log 2>&1; then
  cat download.log >&2
  echo "fetch-cgal-meshes: 'apt-get download libcgal-demo' failed; run 'apt-get update' first" >&2
  exit 1
fi
dpkg-deb --fsys-tarfile libcgal-demo_*.deb | tar -xO ./usr/share/doc/libcgal-dev/data.tar.gz | tar xz data/meshes
rm -rf "$cache/data"
mv data "$cache/data"
touch "$meshes/.complete"
echo "fetch-cgal-meshes: meshes in $meshes"
