#!/usr/bin/env bash
# The two commands of the README:
#   ./dev.sh demo   install what the tool needs, build the library and the `rotorbeam`
#                   executable alone (no tests) in build/ (Python and matplotlib, which draw
#                   the picture, are installed meanwhile), run `rotorbeam demo`
#   ./dev.sh test   install what the tests need too, then what CI runs (.ci/run), in turn:
#                   1. the Release build in build/ (tests, benchmarks and the Python package
#                      included) and every test (CTest);
#                   2. every test again, built with clang, AddressSanitizer and
#                      UndefinedBehaviorSanitizer and without -march=native, in build-asan/;
#                   3. the case reader's libFuzzer target, built in the same build-asan/,
#                      for FUZZ_SECONDS (default 60) seconds (fuzz/README.md).
#                   A stage that fails is named, with the stages not run after it.
# and for development:
#   ./dev.sh build            install what is missing, build build/ whole
#   ./dev.sh fuzz [SECONDS]   step 3 alone, for SECONDS (default 60), corpus kept in build-asan/fuzz-run/
set -euo pipefail
cd "$(dirname "$0")"
BUILD=${BUILD:-build}
JOBS=${JOBS:-$(nproc)}

# What the tool needs to build, what draws its pictures (Python with matplotlib: installing it
# takes about a minute, most of it byte-compiling Python modules, so `demo` installs it while
# the build runs), and what the tests need besides. The tool loads LAPACK at run time
# (liblapack3, the reference LAPACK, or the implementation Debian's alternatives select);
# OpenBLAS is installed beside it for the tests, so that the banded LU's tests run under each.
build_packages=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev
                libcli11-dev libfmt-dev libspectra-dev nettle-dev liblapack3 ninja-build)
picture_packages=(python3 python3-matplotlib python3-numpy)
test_packages=(libgtest-dev libgmock-dev libbenchmark-dev python3-dev pybind11-dev python3-pytest
               clang libclang-rt-14-dev lld libopenblas0-pthread)

install_missing() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
  fi
}

# A new build directory gets Ninja: it schedules every file of every target as soon as its
# inputs exist, where the Makefile generator waits for each library a target links before
# compiling the target's own files (measured with -j2: during 25% of the sanitized build only
# one file was compiling). An existing build directory keeps its generator.
generator() {
  [ -f "$1/CMakeCache.txt" ] || echo "-GNinja"
}

# The Release build is a unity build (CMake's UNITY_BUILD): each target's files are compiled
# in batches of 8, so that the headers and the Eigen templates they share are parsed and
# instantiated once per batch; the library and the executable then take 40% less CPU time.
# The sanitized build compiles each file alone, so that both ways are checked: a name that
# two files' anonymous namespaces both define breaks the first, a missing include the second.
unity=-DCMAKE_UNITY_BUILD=ON

# The whole build: library, executable, tests, benchmarks, Python package.
build() {
  cmake -S . -B "$BUILD" $(generator "$BUILD") -DCMAKE_BUILD_TYPE=Release $unity \
        -DROTORBEAM_TESTS=ON -DROTORBEAM_BENCHMARKS=ON -DROTORBEAM_PYTHON_PACKAGE=ON ${CMAKE_ARGS:-}
  cmake --build "$BUILD" -j "$JOBS"
}

# The executable alone (a build directory configured before keeps its options). Explicit
# returns: it also runs where bash ignores -e (`build_tool || ...`).
build_tool() {
  if [ -f "$BUILD/CMakeCache.txt" ]; then
    cmake -S . -B "$BUILD" ${CMAKE_ARGS:-} || return
  else
    cmake -S . -B "$BUILD" -GNinja -DCMAKE_BUILD_TYPE=Release $unity -DROTORBEAM_TESTS=OFF \
          -DROTORBEAM_BENCHMARKS=OFF -DROTORBEAM_PYTHON_PACKAGE=OFF ${CMAKE_ARGS:-} || return
  fi
  cmake --build "$BUILD" -j "$JOBS" --target rotorbeam
}

# The executable, and meanwhile what draws the picture (apt's lock is free again: the build's
# own packages are in). apt runs at a lower priority: the compiler keeps both cores and apt's
# byte-compiling takes what the build leaves idle. Its output goes to a log, shown if it
# fails; apt is always waited for, never interrupted.
build_demo() {
  mkdir -p "$BUILD"
  local log=$BUILD/install-picture-packages.log status=0
  (renice -n 15 -p $BASHPID >/dev/null; install_missing "${picture_packages[@]}") </dev/null >"$log" 2>&1 &
  local apt=$!
  build_tool || status=$?
  if ! wait "$apt"; then
    cat "$log" >&2
    echo "installing what draws the picture failed (${picture_packages[*]}; log: $log)" >&2
    return 1
  fi
  head -n 1 "$log"
  return "$status"
}

# Sanitizer runs stop at the first report, leaks included, with a stack trace.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

# One clang build serves the sanitized tests and the fuzzer: everything with ASan + UBSan and
# libFuzzer's coverage instrumentation (fuzzer-no-link), the fuzz target in it too.
# lld links a sanitized test program in a quarter of the CPU time of the default linker.
configure_sanitized() {
  CXX=clang++ cmake -S . -B build-asan $(generator build-asan) -DCMAKE_BUILD_TYPE=Debug \
        "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -gline-tables-only" -DCMAKE_EXE_LINKER_FLAGS=-fuse-ld=lld \
        -DROTORBEAM_SANITIZE=ON -DROTORBEAM_FUZZ=ON -DROTORBEAM_PYTHON_PACKAGE=OFF \
        -DROTORBEAM_BENCHMARKS=OFF -DROTORBEAM_TESTS=ON -DROTORBEAM_NATIVE=OFF
}

# clang, which compiles the automatic differentiation under the sanitizers about 2.5 times
# faster than GCC (GCC has the Release build); -O1: -O0 makes the nested automatic
# differentiation too slow, higher levels can hide errors and blur the stacks;
# -gline-tables-only: file and line in the stacks, without full debug info (faster to
# compile and link). Debug keeps Eigen's and our assertions. Without -march=native, so that
# the two passes run the tests on code for the machine's processor (FMA, AVX2) and on
# portable x86-64 code (SSE2, no FMA): the results must agree to round-off on both.
test_sanitized() {
  configure_sanitized
  cmake --build build-asan -j "$JOBS"
  # Every test runs here too. Under the sanitizers a time step costs 50 to 100 times its
  # Release time, so the long simulation tests take a shorter record or a coarser mesh here,
  # with the same assertions (validation/support/sanitized.h), and two skip themselves (CTest
  # counts them as skipped); the Release pass runs them in full.
  ctest --test-dir build-asan --output-on-failure -j "$JOBS"
}

# Seeds: fuzz/seed, fuzz/regression, the example cases and the bad-input files; what the
# fuzzer adds goes to build-asan/fuzz-run/corpus, a finding to build-asan/fuzz-run/artifacts.
fuzz() {
  local seconds=$1
  configure_sanitized
  cmake --build build-asan -j "$JOBS" --target case_reader_fuzz
  mkdir -p build-asan/fuzz-run/corpus build-asan/fuzz-run/artifacts
  echo "fuzzing the case reader for $seconds s (log: build-asan/fuzz-run/fuzz.log)"
  if ! build-asan/fuzz/case_reader_fuzz -max_total_time="$seconds" -timeout=10 \
         -rss_limit_mb=1024 -max_len=8192 -dict=fuzz/case.dict -print_final_stats=1 \
         -artifact_prefix=build-asan/fuzz-run/artifacts/ \
         build-asan/fuzz-run/corpus fuzz/seed fuzz/regression cases validation/bad_input \
         >build-asan/fuzz-run/fuzz.log 2>&1; then
    tail -n 60 build-asan/fuzz-run/fuzz.log
    echo "FAIL: the fuzzer found an input that crashes, leaks, hangs or runs out of memory:" \
         build-asan/fuzz-run/artifacts/* >&2
    return 1
  fi
  grep -E '^Done|stat::number_of_executed_units|stat::peak_rss_mb' build-asan/fuzz-run/fuzz.log
}

# run_stages NAME:FUNCTION...: each in turn; at the first failure, which one failed and which
# were therefore not run.
run_stages() {
  local stages=("$@") i
  for ((i = 0; i < ${#stages[@]}; ++i)); do
    local name=${stages[i]%%:*} fn=${stages[i]#*:}
    echo "=== dev.sh: $name"
    # In a subshell with -e of its own: in a tested context (`if ! fn`) bash would ignore -e
    # inside the function, and a failed configure could be followed by a stale build.
    set +e
    (set -e; $fn)
    local status=$?
    set -e
    if [ $status -ne 0 ]; then
      echo "=== dev.sh: FAILED: $name (exit status $status)" >&2
      [ $((i + 1)) -lt ${#stages[@]} ] &&
        echo "=== dev.sh: not run therefore: $(stage_names "${stages[@]:i+1}")" >&2
      return 1
    fi
  done
  echo "=== dev.sh: passed: $(stage_names "${stages[@]}")"
}

# The names of NAME:FUNCTION stages, comma-separated.
stage_names() {
  local names=() s
  for s in "$@"; do names+=("${s%%:*}"); done
  local IFS=,
  echo "${names[*]}" | sed 's/,/, /g'
}

install_build() { install_missing "${build_packages[@]}"; }
install_all() { install_missing "${build_packages[@]}" "${picture_packages[@]}" "${test_packages[@]}"; }
run_demo() { "$BUILD/rotorbeam" demo --out "$BUILD/demo"; }
test_release() { ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS"; }
fuzz_default() { fuzz "${FUZZ_SECONDS:-60}"; }

case "${1:-}" in
  demo) run_stages "install:install_build" "build (the picture's packages installed beside it):build_demo" \
                   "demo:run_demo" ;;
  test) run_stages "install:install_all" "Release build:build" "Release tests:test_release" \
                   "sanitized build and tests:test_sanitized" "fuzzer:fuzz_default" ;;
  build) run_stages "install:install_all" "build:build" ;;
  fuzz) run_stages "install:install_all" "fuzzer:fuzz ${2:-60}" ;;
  *) echo "usage: ./dev.sh demo|test|build|fuzz [SECONDS]" >&2; exit 2 ;;
esac
