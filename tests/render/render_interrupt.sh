#!/usr/bin/env bash
# Ctrl-C in the middle of `towsim render --frames --video`: towsim stops feeding frames and exits
# 130, and the video is either finished by ffmpeg (and plays, with as many frames as towsim says
# it fed) or removed, never left broken. SIGINT goes to the whole process group, as a terminal's
# Ctrl-C does, so ffmpeg would get it too if it shared towsim's group.
# Usage: render_interrupt.sh TOWSIM SOURCE_DIR WORK_DIR   (exit 77: skipped, no ffmpeg/ffprobe)
set -u
TOWSIM=$1 SRC=$2 WORK=$3
fail() { echo "render_interrupt: $*" >&2; [ -f "$WORK/stderr" ] && cat "$WORK/stderr" >&2; exit 1; }
command -v ffmpeg > /dev/null && command -v ffprobe > /dev/null || { echo "no ffmpeg/ffprobe"; exit 77; }

rm -rf "$WORK" && mkdir -p "$WORK"
VIDEO=$WORK/interrupted.mp4
# 60 s at 25 fps: 1501 small frames, several seconds of work; interrupted after the first 10 %.
# setsid: towsim leads a process group of its own (no fork: a background job of a script is
# not a group leader), as a command started from a shell prompt does.
setsid "$TOWSIM" render "$SRC/scenes/paper_head_waves.yaml" --set simulation.duration=60 \
  --out "$WORK" --frames --size 160x90 --video "$VIDEO" 2> "$WORK/stderr" &
pid=$!
[ "$(ps -o pgid= -p "$pid" | tr -d ' ')" = "$pid" ] || fail "towsim does not lead its own group"
for _ in $(seq 600); do  # the first progress line (150 frames fed to ffmpeg), at most 60 s
  grep -q " frames$" "$WORK/stderr" && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 0.1
done
# ffmpeg (towsim's child) must sit in a group of its own, out of the Ctrl-C's reach.
ffmpeg_pgid=$(ps -o pgid=,comm= --ppid "$pid" | awk '$2 == "ffmpeg" { print $1 }')
[ -n "$ffmpeg_pgid" ] || fail "no ffmpeg child of towsim running"
[ "$ffmpeg_pgid" != "$pid" ] || fail "ffmpeg shares towsim's process group"
kill -INT -- "-$pid" 2> /dev/null
wait "$pid"
rc=$?

[ "$rc" -eq 130 ] || fail "exit $rc, expected 130 (interrupted)"
msg=$(grep "interrupted after" "$WORK/stderr") || fail "no 'interrupted after' message"
echo "$msg"
fed=$(echo "$msg" | sed -n 's/.*interrupted after \([0-9]*\) of \([0-9]*\) frames.*/\1/p')
total=$(echo "$msg" | sed -n 's/.*interrupted after \([0-9]*\) of \([0-9]*\) frames.*/\2/p')
[ -n "$fed" ] && [ "$fed" -lt "$total" ] || fail "not stopped mid-way: $msg"
if [ -e "$VIDEO" ]; then
  echo "$msg" | grep -q "ffmpeg finished .* (playable)" || fail "video kept without saying so"
  frames=$(ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames \
           -of default=nokey=1:noprint_wrappers=1 "$VIDEO") || fail "ffprobe cannot read the video"
  [ "$frames" = "$fed" ] || fail "the video has '$frames' frames, towsim fed $fed"
  echo "render_interrupt: $VIDEO plays: $frames frames decoded"
else
  echo "$msg" | grep -q "removed" || fail "video missing without saying it was removed"
  echo "render_interrupt: $VIDEO removed"
fi
