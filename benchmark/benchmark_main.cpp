// The one main() of floor_benchmarks: CMakeLists.txt links every benchmark/*.cpp into that binary with
// benchmark::benchmark (no main of its own), so benchmark files must not define BENCHMARK_MAIN() themselves.
#include <benchmark/benchmark.h>

BENCHMARK_MAIN();
