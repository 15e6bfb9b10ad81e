#!/usr/bin/env bash
# Installs what is missing, builds tau4d and runs every test: the Release suite built by g++
# (100,000 random cases per property test), the examples, a benchmark smoke run, the README figures
# against a fresh `tau4d paper`, a consumer project built against the installed library, the
# report's browser test (the Python module's unittest runs inside ctest), then a second build by
# clang with AddressSanitizer + UndefinedBehaviorSanitizer, its suite (but the thread-count
# determinism test) with fewer random cases, and clang-tidy over src/ and apps/ on that build
# (without MPI there: OpenMPI's own allocations trip LeakSanitizer; the Release run tests two ranks).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)

# Both compilers link a sanitized program before anything is built: a runtime the install list
# misses fails here in seconds, not after the Release suite.
toolcheck=$(mktemp -d)
trap 'rm -rf "$toolcheck"' EXIT
echo 'int main() { return 0; }' >"$toolcheck/t.cpp"
for cxx in g++ clang++; do
  "$cxx" -fsanitize=address,undefined "$toolcheck/t.cpp" -o "$toolcheck/t" 2>"$toolcheck/err" && "$toolcheck/t" \
    || { cat "$toolcheck/err" >&2; echo "$cxx cannot link a sanitized program: scripts/debian-packages.txt lacks its runtime" >&2; exit 1; }
done

# The code keeps .clang-format's style (clang-format -i on the file mends it).
git ls-files '*.cpp' '*.hpp' 2>/dev/null | xargs clang-format --dry-run --Werror \
  || { echo "clang-format: the files above break .clang-format" >&2; exit 1; }

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTAU4D_BUILD_TESTS=ON -DTAU4D_BUILD_BENCH=ON -DTAU4D_TEST_CASES=100000 \
  -DTAU4D_PYTHON=ON -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null  # the Python tests run in ctest
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure --no-tests=error -j"$jobs"
build/tau4d_bench --benchmark_min_time=0.01 >/dev/null
build/tau4d_scale_sweep --benchmark_min_time=0.01 --benchmark_filter='/(10|100)(/|$)' >/dev/null
bash scripts/readme-figures.sh --check  # the README's figures are those of the current code

# A project of a user's builds against the installed library (find_package(tau4d)) and runs.
rm -rf build/install build/consumer
cmake --install build --prefix build/install >/dev/null
python3 scripts/check-public-headers.py build/install  # the public line: std and Eigen only
python3 scripts/check-modules.py  # every include along the module graph of docs/DESIGN.md
cmake -S tests/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
cmake --build build/consumer -j"$jobs" >/dev/null
build/consumer/consumer

# The report in a real browser: a small paper run ends with its report; chromium checks it.
build/tau4d paper --out build/paper-test --count 8 --first 2 --episodes 20 --quiet >/dev/null
node report/web/test/browser-test.mjs build/paper-test/report.html build/paper-test/report.png

# clang builds the sanitizer suite: a second compiler on the whole tree (it found an order of
# evaluation g++ and clang differ on), and 3.6 min of build where g++ with the sanitizers took 10.
cmake -S . -B build-clang -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTAU4D_SANITIZE=ON -DTAU4D_WITH_MPI=OFF -DTAU4D_BUILD_TESTS=ON -DTAU4D_TEST_CASES=5000 \
  -DTAU4D_PYTHON=OFF -DTAU4D_DEFAULT_MODEL=OFF >/dev/null  # no sanitized extension; no model trained under ASan
cmake --build build-clang -j"$jobs"
# Determinism (plans equal for 1, 2 and 8 threads) runs in the Release suite; under the sanitizers
# it took 111 s alone and adds no memory check the other plans do not make.
# The reports are symbolised by llvm-14's llvm-symbolizer (not on PATH: Debian's unversioned name
# comes with the unlisted `llvm` package).
symbolizer=external_symbolizer_path=/usr/lib/llvm-14/bin/llvm-symbolizer
ASAN_OPTIONS=detect_leaks=1:$symbolizer UBSAN_OPTIONS=print_stacktrace=1:$symbolizer \
  ctest --test-dir build-clang --output-on-failure --no-tests=error -j"$jobs" -E '^Determinism\.'
bash scripts/tidy.sh build-clang  # .clang-tidy's checks, warnings are errors

# Every Debian file both builds used belongs to the install list or its Depends (a Recommends
# installed on this machine by other means would pass the build here and fail on a fresh one).
python3 scripts/check-install-list.py build build-clang

echo "all tests passed"
