'use strict';
// Contract v1, "Loading": require() of the repo root, import of the ES
// module entry and of the package name 'rotlab', and loading twice is cheap.

const { spawnSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { pathToFileURL } = require('url');
const { loadRotLab } = require('../..');
require('./helpers'); // the toBeNear matcher

const ROOT = path.resolve(__dirname, '..', '..');
const ESM_ENTRY = pathToFileURL(path.join(ROOT, 'js', 'index.mjs')).href;

const CONTRACT_FUNCTIONS = [
  'matrixFromQuat',
  'quatFromMatrix',
  'matrixFromEuler',
  'eulerFromMatrix',
  'quatFromEuler',
  'eulerFromQuat',
  'matrixFromAxisAngle',
  'axisAngleFromMatrix',
  'quatFromAxisAngle',
  'axisAngleFromQuat',
  'quatFromRotvec',
  'rotvecFromQuat',
  'matrixFromRotvec',
  'rotvecFromMatrix',
  'rotateVector',
  'quatMultiply',
  'quatConjugate',
  'quatInverse',
  'quatNormalize',
  'rotationBetween',
  'rodrigues',
  'checkMatrix',
  'nearestRotation',
  'slerp',
  'nlerp',
  'interpolate',
  'parseNumber',
  'parseVector',
  'parseMatrix',
  'parseAngle',
  'analyze',
];

// A script that loads the API twice, times the second load and prints one
// result; run as an ES module in a fresh node.
const script = (specifier) => `
import { loadRotLab } from ${JSON.stringify(specifier)};
const rl = await loadRotLab();
const t0 = performance.now();
const again = await loadRotLab();
const secondMs = performance.now() - t0;
const m = again.matrixFromQuat({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 });
console.log(JSON.stringify({ m, secondMs, names: Object.keys(rl) }));
`;

function runModule(source, cwd) {
  const r = spawnSync(process.execPath, ['--input-type=module', '-e', source], { cwd, encoding: 'utf8', timeout: 60000 });
  if (r.status !== 0) throw new Error(`node exited with ${r.status}: ${r.stderr}`);
  return JSON.parse(r.stdout.trim().split('\n').pop());
}

function expectQuarterTurn(m) {
  expect(m).toBeNear(
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    1e-15,
  );
}

describe('CommonJS: require(<repo root>)', () => {
  test('loadRotLab() resolves to the API object with every contract function', async () => {
    const p = loadRotLab();
    expect(typeof p.then).toBe('function');
    const rl = await p;
    for (const name of CONTRACT_FUNCTIONS) expect(typeof rl[name]).toBe('function');
    expectQuarterTurn(rl.matrixFromQuat({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }));
  });

  test('loading twice is allowed and cheap after the first time', async () => {
    const first = await loadRotLab();
    const t0 = performance.now();
    const second = await loadRotLab();
    expect(performance.now() - t0).toBeLessThan(50);
    expectQuarterTurn(second.matrixFromQuat({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }));
    expectQuarterTurn(first.matrixFromQuat({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }));
  });
});

describe('ES module', () => {
  test('import { loadRotLab } from js/index.mjs works, and the second load is quick', () => {
    const out = runModule(script(ESM_ENTRY), os.tmpdir());
    expectQuarterTurn(out.m);
    expect(out.secondMs).toBeLessThan(50);
    expect(out.names).toEqual(expect.arrayContaining(CONTRACT_FUNCTIONS));
  });

  test("import { loadRotLab } from 'rotlab' inside the package (self-reference through exports)", () => {
    const out = runModule(script('rotlab'), ROOT);
    expectQuarterTurn(out.m);
  });

  describe('with the package linked under node_modules', () => {
    let dir;
    beforeAll(() => {
      dir = fs.mkdtempSync(path.join(os.tmpdir(), 'rotlab-link-'));
      fs.mkdirSync(path.join(dir, 'node_modules'));
      fs.symlinkSync(ROOT, path.join(dir, 'node_modules', 'rotlab'), 'dir');
    });
    afterAll(() => {
      fs.rmSync(dir, { recursive: true, force: true });
    });

    test("import { loadRotLab } from 'rotlab'", () => {
      const out = runModule(script('rotlab'), dir);
      expectQuarterTurn(out.m);
      expect(out.secondMs).toBeLessThan(50);
    });

    test("require('rotlab')", () => {
      const source = `require('rotlab').loadRotLab().then((rl) => console.log(JSON.stringify(rl.matrixFromQuat({ w: Math.SQRT1_2, x: 0, y: 0, z: Math.SQRT1_2 }))))`;
      const r = spawnSync(process.execPath, ['-e', source], { cwd: dir, encoding: 'utf8', timeout: 60000 });
      expect(r.stderr).toBe('');
      expect(r.status).toBe(0);
      expectQuarterTurn(JSON.parse(r.stdout));
    });
  });
});
