# The named steps of scripts/setup and scripts/sanitize (sourced, not run).
#
#   say "text"                      one progress line: "$WHO: text"
#   run_step NAME "hint" cmd...     runs cmd with its output kept in $LOGS/NAME.log; when it fails,
#                                   one line says which step, why and what to do, then the tool's
#                                   own last lines follow, and the script exits 1
#   build_tree NAME TREE [ARGS...]  cmake --build TREE ARGS with a progress line at every tenth of
#                                   the way, compiler warnings and errors shown whole, and a closing
#                                   line with the time taken and the number of warnings
#   stage NAME                      starts a timed stage (the one before ends there); stage_end
#                                   ends the last. "NAME SECONDS" lines go to $RINGSIDE_STAGE_LOG
#                                   (scripts/test sets it and closes with the table of stages)
# WHO (the script's name) and LOGS (a folder) must be set first.
# The compiler cache (ccache, when installed): kept outside the clone, in the user's cache folder,
# with paths taken relative to the clone, so that a fresh clone anywhere hits what an earlier one
# compiled. CCACHE_LAUNCHER holds the CMake flags that use it (empty without ccache).
CCACHE_LAUNCHER=()
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_DIR="${CCACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/ccache}"
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  export CCACHE_NOHASHDIR=1  # the sanitizer tree's -g: the build folder is not part of the key
  CCACHE_LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

say() { printf '%s: %s\n' "$WHO" "$*"; }

_stage_name=""
stage_end() {
  if [ -n "$_stage_name" ] && [ -n "${RINGSIDE_STAGE_LOG:-}" ]; then
    printf '%s %d\n' "$_stage_name" $((SECONDS - _stage_start)) >>"$RINGSIDE_STAGE_LOG"
  fi
  _stage_name=""
}
stage() {
  stage_end
  _stage_name=$1
  _stage_start=$SECONDS
}

# Seconds since the script started, as 1m05s.
elapsed() { printf '%dm%02ds' $((SECONDS / 60)) $((SECONDS % 60)); }

fail_step() {  # NAME HINT LOG RC
  printf '%s: error: step %s failed (exit %s): %s (whole log: %s)\n' "$WHO" "$1" "$4" "$2" "$3" >&2
  if [ -s "$3" ]; then
    printf -- '--- the last lines of %s:\n' "$3" >&2
    tail -n 25 "$3" >&2
  fi
  exit 1
}

run_step() {  # NAME HINT cmd...
  local name=$1 hint=$2 log="$LOGS/$1.log" rc=0
  shift 2
  mkdir -p "$LOGS"
  "$@" >"$log" 2>&1 || rc=$?
  [ "$rc" -eq 0 ] || fail_step "$name" "$hint" "$log" "$rc"
}

# A line-by-line filter in bash, not awk: Debian's mawk reads a pipe in blocks, which held the
# progress lines back for minutes.
build_progress() {  # NAME < make's output
  local next=10 follow=0 line p what start=$SECONDS
  while IFS= read -r line; do
    if [[ $line =~ ^\[\ *([0-9]+)%\] ]]; then
      follow=0
      p=${BASH_REMATCH[1]}
      if [ "$p" -ge "$next" ] && [ "$p" -lt 100 ]; then
        what=${line##* }
        what=${what/CMakeFiles\/*.dir\//}
        what=${what%.o}
        printf '%s: %s %3d%% (%dm%02ds) %s\n' "$WHO" "$1" "$p" $(((SECONDS - start) / 60)) $(((SECONDS - start) % 60)) "$what"
        while [ "$next" -le "$p" ]; do next=$((next + 10)); done
      fi
    elif [[ $line =~ (warning|error|note):|undefined\ reference|\*\*\* ]]; then
      printf '%s\n' "$line"
      follow=3
    elif [ "$follow" -gt 0 ]; then
      printf '%s\n' "$line"
      follow=$((follow - 1))
    fi
  done
}

build_tree() {  # NAME TREE [cmake --build arguments]
  local name=$1 tree=$2 log="$LOGS/$1.log" rc=0 start=$SECONDS
  shift 2
  mkdir -p "$LOGS"
  # Make's "[ 42%] Building CXX object dir/CMakeFiles/target.dir/file.cpp.o" lines become one line
  # per tenth; diagnostics ("file:line:col: warning: ...", with the source lines that follow) and
  # make's own errors pass through whole, so that they stand out.
  set +e
  cmake --build "$tree" -j"$(nproc)" "$@" -- --no-print-directory 2>&1 | tee "$log" | build_progress "$name"
  rc=${PIPESTATUS[0]}
  set -e
  local warnings
  warnings=$(grep -c ': warning:' "$log" || true)
  if [ "$rc" -ne 0 ]; then
    fail_step "$name" "the build stopped: the first error above says where; fix it and rerun" "$log" "$rc"
  fi
  local took=$((SECONDS - start))
  say "$name: done in $((took / 60))m$(printf '%02d' $((took % 60)))s, $warnings warning(s)$([ "$warnings" -gt 0 ] && echo " (shown above; $log)")"
}

test_tree() {  # TREE [ctest arguments]: the suite, then its compact summary (scripts/lib/ctest-summary.mjs)
  local tree=$1 rc=0 start=$SECONDS
  shift
  mkdir -p "$tree/logs"
  rm -f "$tree/logs/ctest.xml"
  (cd "$tree" && ctest --output-on-failure --no-label-summary -j"$(nproc)" --output-junit "$PWD/logs/ctest.xml" "$@") || rc=$?
  if [ -f "$tree/logs/ctest.xml" ] && command -v node >/dev/null 2>&1; then
    (cd "$tree" && ctest --show-only=json-v1 "$@" >logs/ctest-tests.json 2>/dev/null) || true
    node scripts/lib/ctest-summary.mjs "$tree" "$tree/logs/ctest.xml" "$tree/logs/ctest-tests.json" $((SECONDS - start)) || true
  fi
  return "$rc"
}
