#!/bin/sh
# tutorial_test.sh ADAPT -- every chapter of docs/tutorial runs, and prints
# what its "-- expect:" lines say it should; the spec chapter passes under
# adapt test; the pose graph's drawing is of the graph as it is now.
set -u
adapt=$1
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
n=0
for scene in "$root"/docs/tutorial/[0-9]*.lua; do
  case "$scene" in *_spec.lua) continue ;; esac
  out=$("$adapt" run "$scene" --no-render --quiet 2>&1) || fail "$(basename "$scene"): exit status $?: $out"
  grep '^-- expect: ' "$scene" | sed 's/^-- expect: //' > "$tmp/expect"
  [ -s "$tmp/expect" ] || fail "$(basename "$scene") says nothing it expects"
  while IFS= read -r want; do
    echo "$out" | grep -qF -- "$want" || fail "$(basename "$scene"): no '$want' in: $out"
  done < "$tmp/expect"
  n=$((n + 1))
done
for spec in "$root"/docs/tutorial/*_spec.lua; do
  out=$(cd "$tmp" && "$adapt" test "$spec" 2>&1) || fail "$(basename "$spec"): $out"
  n=$((n + 1))
done
"$adapt" graph "$root/assets/humanoid.graph.json" --dot > "$tmp/graph.dot"
cmp -s "$tmp/graph.dot" "$root/docs/tutorial/diagrams/humanoid_graph.dot" ||
  fail "docs/tutorial/diagrams/humanoid_graph.dot is not the graph as it is: run docs/tutorial/diagrams/make"
echo "tutorial: $n chapters ran as their pages say"
