// SPDX-License-Identifier: MIT
// bench_bindings.cpp: the sample cases of `samba-choreo bench` (src/samples/samples.h) for the
// WebAssembly benchmarks and tests, in a module of their own (samba-bench.js) that the page does not
// load: built by the same code as the native tool's, so the WebAssembly timings and digest are of
// bit-identical inputs.
//
//   _benchCases()  the cases `samba-choreo bench` times, as [{name, json}] (json a choreography file)
//   _crowdCases()  those of `samba-choreo bench crowds`, the same way
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <vector>

#include "core/model/choreography_json.h"
#include "samples/samples.h"

using emscripten::val;

namespace {

val casesAsFiles(const std::vector<samba::BenchCase>& cases) {
  val out = val::array();
  for (const samba::BenchCase& benchCase : cases) {
    val entry = val::object();
    entry.set("name", benchCase.name);
    entry.set("json", samba::writeChoreography(benchCase.choreography));
    out.call<void>("push", entry);
  }
  return out;
}

val benchCases() { return casesAsFiles(samba::benchCases()); }
val crowdCases() { return casesAsFiles(samba::crowdCases()); }

}  // namespace

EMSCRIPTEN_BINDINGS(samba_bench) {
  emscripten::function("_benchCases", &benchCases);
  emscripten::function("_crowdCases", &crowdCases);
}
