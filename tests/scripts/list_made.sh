#!/usr/bin/env bash
# scripts/lib/list-made (the main job's closing lines) names every file made after the stamp with
# its size, folds a folder of many new files into one line, and marks older files as such.
#   tests/scripts/list_made.sh WORKDIR
set -uo pipefail
cd "$(dirname "$0")/../.."
fail() { echo "FAIL: $*" >&2; exit 1; }
w=${1:?work dir}
rm -rf "$w" && mkdir -p "$w/assets" "$w/frames"
echo old >"$w/assets/kept.glb"
touch -d '2 minutes ago' "$w/assets/kept.glb"
touch -d '1 minute ago' "$w/stamp"
head -c 2048 /dev/zero >"$w/assets/take.glb"
head -c 3000 /dev/zero >"$w/assets/clips_simplified.glb"
for i in $(seq -w 1 25); do head -c 1024 /dev/zero >"$w/frames/frame_000$i.png"; done
out=$(scripts/lib/list-made "$w/stamp" "$w/assets" "$w/frames" "$w/absent.mp4") || fail "list-made exited $?"
echo "$out"
grep -Eq "^  $w/assets/take.glb +2\.0KiB$" <<<"$out" || fail "take.glb is not listed with its size"
grep -Eq "^  $w/assets/clips_simplified.glb +2\.9KiB$" <<<"$out" || fail "clips_simplified.glb is not listed with its size"
grep -Eq "^  $w/frames/ +25\.0KiB  \(25 files, the last frame_00025.png\)$" <<<"$out" || fail "the frames are not one line"
grep -Eq "^  $w/assets/kept.glb +4\.0B  \(up to date from an earlier run\)$" <<<"$out" || fail "the older file is not marked"
grep -q "absent" <<<"$out" && fail "a path that does not exist is listed"
[ "$(grep -c "^  " <<<"$out")" = 4 ] || fail "expected 4 lines"
# The closing line names what was made, and neither the older file nor the absent video.
next=$(scripts/lib/next-line "$w/stamp" "$w/frames" "$w/absent.mp4" "$w/assets/kept.glb" "$w/assets/take.glb") || fail "next-line exited $?"
echo "$next"
[ "$next" = "run: next: open $w/frames/ and $w/assets/take.glb; docs/viewer.md has the viewer's keys, docs/index.md the rest" ] \
  || fail "the closing line does not name exactly the frames and take.glb"
echo ok
