'use strict';
// Two builds of the module, one call at a time (the cases of
// bench/single.cjs), in one process and interleaved: every repetition times
// each case once in each build, in a shuffled order, so that a busy machine
// slows both alike. Prints ns per call and B / A (median over the
// repetitions, and their range).
//   node bench/variants/single-ab.cjs ROOT_A ROOT_B [--reps 9] [--ms 30] [--only REGEX] [--json FILE]
// A root is a package folder (js/ and build/wasm/rotlab_core.{js,wasm}),
// e.g. the worktree or a copy of js/ next to a variant's build.
const fs = require('fs');
const path = require('path');
const { cases } = require('../single_cases.cjs');

const K = 1024;
const MASK = K - 1;

function args() {
  const a = { roots: [], reps: 9, ms: 30, only: null, json: null };
  const v = process.argv.slice(2);
  for (let i = 0; i < v.length; i++) {
    if (v[i] === '--reps') a.reps = Number(v[++i]);
    else if (v[i] === '--ms') a.ms = Number(v[++i]);
    else if (v[i] === '--only') a.only = new RegExp(v[++i]);
    else if (v[i] === '--json') a.json = path.resolve(v[++i]);
    else a.roots.push(path.resolve(v[i]));
  }
  if (a.roots.length !== 2) throw new Error('single-ab: give two package roots');
  return a;
}

// Its own loop per (case, build), so each call site stays monomorphic.
function makeLoop(f, keep) {
  // eslint-disable-next-line no-new-func
  return new Function(
    'f',
    'keep',
    'MASK',
    'return function run(count) { for (let i = 0; i < count; i++) { const j = i & MASK; keep[j] = f(j); } };',
  )(f, keep, MASK);
}

function cpuNs(run, count) {
  const c0 = process.cpuUsage();
  run(count);
  const c = process.cpuUsage(c0);
  return ((c.user + c.system) * 1000) / count;
}

function calibrate(run, ms) {
  for (let count = 256; ; count *= 4) {
    const t0 = process.hrtime.bigint();
    run(count);
    const el = Number(process.hrtime.bigint() - t0) / 1e6;
    if (el >= ms / 4 || count > 1e8) return Math.max(256, Math.round((count * ms) / Math.max(el, 1e-3)));
  }
}

const median = (xs) => {
  const s = [...xs].sort((x, y) => x - y);
  return s.length % 2 ? s[s.length >> 1] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
};

function shuffle(xs, seed) {
  let s = seed >>> 0;
  for (let i = xs.length - 1; i > 0; i--) {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    const j = s % (i + 1);
    [xs[i], xs[j]] = [xs[j], xs[i]];
  }
  return xs;
}

async function main() {
  const a = args();
  const THREE = await import('three');
  const glm = require('gl-matrix');
  const builds = [];
  for (const root of a.roots) builds.push({ root, list: cases({ rl: await require(root).loadRotLab(), THREE, glm, K }) });
  const keys = builds[0].list.map((c) => c.key).filter((k) => !a.only || a.only.test(k));
  const tasks = [];
  for (const key of keys)
    for (const [b, build] of builds.entries()) {
      const c = build.list.find((x) => x.key === key);
      const keep = new Array(K).fill(null);
      tasks.push({ key, label: c.label, b, run: makeLoop(c.rotlab.f, keep), samples: [] });
    }
  for (const t of tasks) t.run(4 * K);
  for (const t of tasks) t.count = calibrate(t.run, a.ms);
  for (let rep = 0; rep < a.reps; rep++) for (const t of shuffle([...tasks], 11 + rep)) t.samples.push(cpuNs(t.run, t.count));
  const rows = keys.map((key) => {
    const [ta, tb] = [0, 1].map((b) => tasks.find((t) => t.key === key && t.b === b));
    const ratios = ta.samples.map((x, r) => tb.samples[r] / x);
    const best = Math.min(...tb.samples) / Math.min(...ta.samples);
    return {
      key,
      label: ta.label,
      a: median(ta.samples),
      b: median(tb.samples),
      ratio: median(ratios),
      min: Math.min(...ratios),
      max: Math.max(...ratios),
      best,
    };
  });
  console.log(
    `A = ${a.roots[0]}\nB = ${a.roots[1]}\nns per call (CPU, median of ${a.reps}); B / A: median (range), and of the fastest repetitions (steadier on a busy machine)`,
  );
  for (const r of rows)
    console.log(
      `${r.label.padEnd(34)} ${r.a.toFixed(1).padStart(8)} ${r.b.toFixed(1).padStart(8)}   ${r.ratio.toFixed(3)} (${r.min.toFixed(2)}–${r.max.toFixed(2)})   fastest ${r.best.toFixed(3)}`,
    );
  const geo = (k) => Math.exp(rows.reduce((s, r) => s + Math.log(r[k]), 0) / rows.length);
  console.log(`geometric mean of B / A: ${geo('ratio').toFixed(3)} (medians), ${geo('best').toFixed(3)} (fastest)`);
  if (a.json)
    fs.writeFileSync(a.json, JSON.stringify({ roots: a.roots, reps: a.reps, rows, geo: geo('ratio'), geoFastest: geo('best') }, null, 1));
}

main().catch((e) => {
  console.error(e.stack || String(e));
  process.exit(1);
});
