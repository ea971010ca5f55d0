#!/usr/bin/env bash
# What scripts/setup does for the main job and for the tests, and how a failed step reads.
#   tests/scripts/setup_steps.sh main-needs-no-test-tools | npm-unreachable WORKDIR
set -uo pipefail
cd "$(dirname "$0")/../.."
fail() { echo "FAIL: $*" >&2; exit 1; }

case "${1:-}" in
  main-needs-no-test-tools)
    # The main job's setup has no npm step and installs no test-only package; the tests' has both
    # (so that this test would see them if they moved).
    main=$(scripts/setup --plan) || fail "scripts/setup --plan exited $?"
    tests=$(scripts/setup --tests --plan) || fail "scripts/setup --tests --plan exited $?"
    echo "main:  $main"
    echo "tests: $tests"
    grep -q "^setup (main): steps packages takes configure build pack$" <<<"$main" || fail "main steps are not packages takes configure build pack"
    grep -q "^setup (tests): steps packages takes npm configure build pack$" <<<"$tests" || fail "the tests' steps lack npm"
    for p in libgtest-dev libbenchmark-dev assimp-utils xvfb clang; do
      grep -qw -- "$p" <<<"$main" && fail "the main job installs the test-only package $p"
      grep -qw -- "$p" <<<"$tests" || fail "the tests do not install $p"
    done
    # scripts/run sets up the main profile, scripts/test the tests'.
    grep -qx "scripts/setup" scripts/run || fail "scripts/run does not call plain scripts/setup"
    grep -qx "scripts/setup --tests" scripts/test || fail "scripts/test does not call scripts/setup --tests"
    echo "ok"
    ;;
  npm-unreachable)
    # The npm step against an unreachable registry (and an empty cache, so nothing comes from it):
    # exit 1, and the first line says which step failed, why and what to do, before npm's own output.
    work=${2:?work dir}
    rm -rf "$work" && mkdir -p "$work/js" "$work/cache" "$work/logs"
    cp tests/js/package.json tests/js/package-lock.json "$work/js/"
    RINGSIDE_JS_DIR="$work/js" RINGSIDE_SETUP_LOGS="$work/logs" npm_config_cache="$work/cache" \
      npm_config_registry="http://127.0.0.1:9/" npm_config_fetch_retries=0 npm_config_fetch_timeout=5000 \
      npm_config_offline=false npm_config_prefer_online=true \
      scripts/setup --tests --only npm >"$work/out" 2>"$work/err"
    rc=$?
    echo "exit $rc"; echo "--- stdout"; cat "$work/out"; echo "--- stderr"; head -n 12 "$work/err"
    [ "$rc" = 1 ] || fail "expected exit 1, got $rc"
    head -n 1 "$work/err" | grep -q "^setup: error: step npm failed (exit [0-9]*): npm could not install the test checkers from http://127.0.0.1:9/: check the network, or point npm_config_registry at a reachable mirror, then rerun scripts/test (the main job, scripts/run, does not need them) (whole log: $work/logs/npm.log)$" \
      || fail "the first stderr line does not name the step, the cause and the remedy"
    sed -n '2,$p' "$work/err" | grep -qi "npm" || fail "npm's own output does not follow"
    [ ! -d "$work/js/node_modules" ] || [ -z "$(ls "$work/js/node_modules")" ] || fail "a failed npm step left node_modules"
    echo "ok"
    ;;
  *) echo "usage: $0 main-needs-no-test-tools | npm-unreachable WORKDIR" >&2; exit 2 ;;
esac
