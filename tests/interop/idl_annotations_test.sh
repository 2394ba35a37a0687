#!/bin/sh
# idl/uavsim.idl declares the extensibility of every struct (@final), which
# DDS-XTypes makes the wire format of plain CDR (XCDR1) as Fast DDS 2.9
# writes it:
# - every struct is annotated, and Cyclone's idlc compiles the file without
#   warning (it warns when a struct leaves its extensibility to the default);
# - fastddsgen generates the same code with and without the annotations,
#   apart from the Java object ids its comments carry (which change every
#   run), so the annotations leave Fast DDS's wire behaviour unchanged.
# Usage: idl_annotations_test.sh IDL IDLC FASTDDSGEN OUT_DIR
set -u
idl=$1 idlc=$2 fastddsgen=$3 out=$4
rm -rf "$out"
mkdir -p "$out/idlc" "$out/final" "$out/plain"

structs=$(grep -c '^[[:space:]]*\(@[a-z]*[[:space:]]\+\)*struct ' "$idl")
final=$(grep -c '^[[:space:]]*@final[[:space:]]\+struct ' "$idl")
if [ "$structs" -eq 0 ] || [ "$structs" -ne "$final" ]; then
  echo "$idl: $final of $structs structs are @final" >&2
  exit 1
fi
echo "ok: all $structs structs of $idl are @final"

if ! (cd "$out/idlc" && "$idlc" "$idl") >"$out/idlc.log" 2>&1; then
  echo "idlc failed:" >&2
  cat "$out/idlc.log" >&2
  exit 1
fi
if [ -s "$out/idlc.log" ]; then
  echo "idlc printed warnings:" >&2
  cat "$out/idlc.log" >&2
  exit 1
fi
echo "ok: idlc compiles $idl without a warning"

# Same file name in both directories: the generated names depend on it.
cp "$idl" "$out/final/uavsim.idl"
sed 's/@final[[:space:]]\+struct /struct /' "$idl" >"$out/plain/uavsim.idl"
if grep -q '@final[[:space:]]\+struct' "$out/plain/uavsim.idl"; then
  echo "could not strip the annotations" >&2
  exit 1
fi
for v in final plain; do
  mkdir -p "$out/$v/gen"
  if ! (cd "$out/$v" && "$fastddsgen" -replace -d gen uavsim.idl) >"$out/fastddsgen_$v.log" 2>&1; then
    echo "fastddsgen ($v) failed:" >&2
    cat "$out/fastddsgen_$v.log" >&2
    exit 1
  fi
done
n=0
for f in uavsim.h uavsim.cxx uavsimPubSubTypes.h uavsimPubSubTypes.cxx; do
  for v in final plain; do
    [ -s "$out/$v/gen/$f" ] || { echo "fastddsgen ($v) wrote no $f" >&2; exit 1; }
    sed 's/@[0-9a-f]*$//' "$out/$v/gen/$f" >"$out/$v/$f.normalized"
  done
  if ! cmp -s "$out/final/$f.normalized" "$out/plain/$f.normalized"; then
    echo "fastddsgen output $f differs with @final:" >&2
    diff "$out/plain/$f.normalized" "$out/final/$f.normalized" | head -20 >&2
    exit 1
  fi
  n=$((n + $(wc -l <"$out/final/$f.normalized")))
done
echo "ok: fastddsgen output with and without @final is identical ($n lines, Java object ids aside)"
