'use strict';
// Compares builds of the wasm module on the zero-copy batch path, in one
// process and interleaved (with three.js and gl-matrix as yardsticks), so that
// a noisy machine affects them alike.
// Usage: node bench/variants/compare.cjs [--n 1000000] [--reps 9] [--min] DIR...
//   (DIR holds rotlab_core.{js,wasm}; the first is the baseline)
const path = require('path');
const B = require('../run.cjs');

async function main() {
  const argv = process.argv.slice(2);
  let n = 1e6,
    reps = 9,
    stat = 'median';
  const dirs = [];
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--n') n = Number(argv[++i]);
    else if (argv[i] === '--reps') reps = Number(argv[++i]);
    // --min: the fastest repetition, steadier than the median on a busy machine for A/B decisions
    else if (argv[i] === '--min') stat = 'min';
    else dirs.push(path.resolve(argv[i]));
  }
  const mods = [];
  for (const d of dirs)
    mods.push({ name: path.basename(d) === 'wasm' ? path.basename(path.dirname(d)) : path.basename(d), rl: await B.loadModule(d) });
  const data = B.makeData(n, mods[0].rl);
  const tasks = [];
  for (const [k, m] of mods.entries()) {
    const impls = await B.implementations(m.rl, data, 1);
    const zc = impls.find((i) => i.key === 'zeroCopy');
    const cp = impls.find((i) => i.key === 'copy');
    tasks.push({ name: `${m.name} zero-copy`, impl: zc });
    tasks.push({ name: `${m.name} copies`, impl: cp });
    if (k === 0) for (const key of ['three', 'glmatrix', 'floor']) tasks.push({ name: key, impl: impls.find((i) => i.key === key) });
  }
  for (const t of tasks) for (const [op] of B.OPS) (t.impl.ops[op](), t.impl.ops[op]());
  const samples = tasks.map(() => Object.fromEntries(B.OPS.map(([op]) => [op, []])));
  let seed = 1;
  for (let r = 0; r < reps; r++) {
    const order = [];
    tasks.forEach((t, i) => B.OPS.forEach(([op]) => order.push([i, op])));
    for (let i = order.length - 1; i > 0; i--) {
      seed = (seed * 1103515245 + 12345) >>> 0;
      const j = seed % (i + 1);
      [order[i], order[j]] = [order[j], order[i]];
    }
    for (const [i, op] of order) samples[i][op].push(B.timeOnce(tasks[i].impl.ops[op], n).cpu);
  }
  const med = samples.map((s) => Object.fromEntries(B.OPS.map(([op]) => [op, stat === 'min' ? Math.min(...s[op]) : B.median(s[op])])));
  const w = Math.max(...tasks.map((t) => t.name.length));
  console.log(`ns per item, CPU time, ${stat} of ${reps}, n = ${n}; (ratio to ${tasks[0].name})`);
  console.log(''.padEnd(w) + B.OPS.map(([op]) => op.padStart(22)).join(''));
  tasks.forEach((t, i) =>
    console.log(
      t.name.padEnd(w) + B.OPS.map(([op]) => `${med[i][op].toFixed(1)} (${(med[i][op] / med[0][op]).toFixed(2)})`.padStart(22)).join(''),
    ),
  );
}
main().catch((e) => {
  console.error(e.stack || String(e));
  process.exit(1);
});
