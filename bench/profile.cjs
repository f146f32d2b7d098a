'use strict';
// Where the time of one operation goes: runs it in a loop under V8's CPU
// profiler (node:inspector) and prints the functions by self time. Use a
// build with wasm function names:
//
//   bench/variants/build.sh prof - "" "--profiling-funcs"
//   node bench/profile.cjs --module build/variants/prof/wasm bulk:rotateVectors
//   node bench/profile.cjs --module build/variants/prof/wasm single:quatFromMatrix
//
// bulk:OP is an rl.batch operation of bench/bulk_impls.cjs on n = 1e6 items
// (zero-copy buffers; bulk-copy:OP with plain Float64Arrays); single:KEY a
// case of bench/single_cases.cjs (RotLab's call).
const fs = require('fs');
const path = require('path');
const inspector = require('node:inspector');
const { makeApi } = require('../js/api.cjs');
const { makeData, implementations } = require('./bulk_impls.cjs');
const { cases } = require('./single_cases.cjs');

async function target(rl, what) {
  const [kind, name] = what.split(':');
  if (kind === 'bulk' || kind === 'bulk-copy') {
    const d = makeData(1e6, rl);
    const impls = await implementations(rl, await import('three'), d, 1);
    const impl = impls.find((i) => i.key === (kind === 'bulk' ? 'zeroCopy' : 'copy'));
    return { run: impl.ops[name], times: 40 };
  }
  const c = cases({ rl, THREE: await import('three'), glm: require('gl-matrix'), K: 1024 }).find((x) => x.key === name);
  if (!c) throw new Error(`profile: no single-call case ${name}`);
  const f = c.rotlab.f;
  return {
    run: () => {
      for (let j = 0; j < 1024; j++) f(j);
    },
    times: 400,
  };
}

function post(session, method, params) {
  return new Promise((resolve, reject) => session.post(method, params, (e, r) => (e ? reject(e) : resolve(r))));
}

// Self time per function name, as percentages of all samples.
function selfTimes(profile) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const self = new Map();
  let total = 0;
  profile.samples.forEach((id, i) => {
    const n = byId.get(id);
    const dt = profile.timeDeltas[i] || 0;
    const key = n.callFrame.functionName || `(${path.basename(n.callFrame.url) || 'anonymous'})`;
    self.set(key, (self.get(key) || 0) + dt);
    total += dt;
  });
  return [...self].sort((a, b) => b[1] - a[1]).map(([k, t]) => [k, (100 * t) / total]);
}

async function main() {
  const argv = process.argv.slice(2);
  let dir = path.join(__dirname, '..', 'build', 'wasm'),
    top = 12;
  const what = [];
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--module') dir = path.resolve(argv[++i]);
    else if (argv[i] === '--top') top = Number(argv[++i]);
    else what.push(argv[i]);
  }
  const rl = makeApi(await require(path.join(dir, 'rotlab_core.js'))({ wasmBinary: fs.readFileSync(path.join(dir, 'rotlab_core.wasm')) }));
  const session = new inspector.Session();
  session.connect();
  for (const w of what) {
    const t = await target(rl, w);
    for (let i = 0; i < t.times / 4; i++) t.run(); // warm-up: JIT tiers
    await post(session, 'Profiler.enable');
    await post(session, 'Profiler.setSamplingInterval', { interval: 100 });
    await post(session, 'Profiler.start');
    for (let i = 0; i < t.times; i++) t.run();
    const { profile } = await post(session, 'Profiler.stop');
    console.log(`\n${w}: self time`);
    for (const [k, p] of selfTimes(profile).slice(0, top)) console.log(`${p.toFixed(1).padStart(6)}%  ${k.slice(0, 120)}`);
  }
}

main().catch((e) => {
  console.error(e.stack || String(e));
  process.exit(1);
});
