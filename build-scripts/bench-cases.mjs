// SPDX-License-Identifier: MIT
// bench-cases.mjs: the sample cases of `samba-choreo bench` and `samba-choreo bench crowds`
// (src/samples/samples.h), made by the WebAssembly bench module (web/wasm/samba-bench.js, built by
// build-wasm.sh from src/wasm/bench_bindings.cpp), which the page does not load. Node only.
//
//   const { benchCases, crowdCases } = await loadBenchCases();
//   benchCases()   // [{name, json}], json a choreography file, bit for bit the native tool's case
import { readFileSync } from 'node:fs';

export async function loadBenchCases() {
  const { default: createSambaBench } = await import('../web/wasm/samba-bench.js');
  const module = await createSambaBench({ wasmBinary: readFileSync(new URL('../web/wasm/samba-bench.wasm', import.meta.url)) });
  return { benchCases: () => module._benchCases(), crowdCases: () => module._crowdCases() };
}
