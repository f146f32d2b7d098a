'use strict';
// BVH CHANNELS input (web/lib/bvh.js): the line and one frame's values are
// read as text, the joint's rotation is the product of its rotation channels
// in the order given (R = R_first · R_second · R_third, degrees), and every
// bad or hostile line gets a clear, translatable message.

const { execFileSync } = require('child_process');
const { loadRotLab } = require('../..');
const h = require('./helpers');
const { loadWebModules } = require('./web-module.cjs');

const { DEG, PI } = h;
const PYTHON = '/usr/bin/python3'; // Debian's, with python3-scipy

let rl;
let bvh;
let i18n;
beforeAll(async () => {
  rl = await loadRotLab();
  // One bundle, so that bvh.js registers its Chinese in the i18n module we read.
  ({ bvh, i18n } = loadWebModules({ bvh: 'web/lib/bvh.js', i18n: 'web/lib/i18n.js' }));
});

// An error of bvh.js: its field and its English template.
function failure(f) {
  try {
    f();
  } catch (e) {
    return { field: e.field, key: e.key, params: e.params, message: e.message, isBvh: e instanceof bvh.BvhError };
  }
  throw new Error('expected an error');
}

describe('parseChannels', () => {
  test('reads the CHANNELS lines of BVH files, with or without the prefix, in any case and spacing', () => {
    expect(bvh.parseChannels('CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation')).toEqual([
      'Xposition',
      'Yposition',
      'Zposition',
      'Zrotation',
      'Xrotation',
      'Yrotation',
    ]);
    expect(bvh.parseChannels('\t\tCHANNELS 3 Zrotation Yrotation Xrotation\r\n')).toEqual(['Zrotation', 'Yrotation', 'Xrotation']);
    expect(bvh.parseChannels('channels 3 zrotation XROTATION Yrotation')).toEqual(['Zrotation', 'Xrotation', 'Yrotation']);
    expect(bvh.parseChannels('Yrotation Xrotation Zrotation')).toEqual(['Yrotation', 'Xrotation', 'Zrotation']);
    expect(bvh.parseChannels('3 Yrotation Xrotation Zrotation')).toEqual(['Yrotation', 'Xrotation', 'Zrotation']);
    expect(bvh.parseChannels('CHANNELS 1 Zrotation')).toEqual(['Zrotation']);
  });

  test('a count that disagrees with the names, a missing count or no names', () => {
    expect(failure(() => bvh.parseChannels('CHANNELS 3 Zrotation Xrotation'))).toMatchObject({
      field: 'channels',
      message: 'CHANNELS 3 announces 3 channels, but 2 names follow.',
    });
    expect(failure(() => bvh.parseChannels('CHANNELS 6 Zrotation Xrotation Yrotation')).message).toMatch(/announces 6 channels, but 3/);
    expect(failure(() => bvh.parseChannels('CHANNELS Zrotation Xrotation Yrotation')).message).toMatch(
      /followed by the number of channels, not "Zrotation"/,
    );
    expect(failure(() => bvh.parseChannels('CHANNELS')).message).toMatch(/^Paste a CHANNELS line/);
    expect(failure(() => bvh.parseChannels('   ')).message).toMatch(/^Paste a CHANNELS line/);
    expect(failure(() => bvh.parseChannels('CHANNELS 0')).message).toMatch(/^Paste a CHANNELS line/);
  });

  test('an unknown channel is named, and the six names BVH knows are listed', () => {
    const e = failure(() => bvh.parseChannels('CHANNELS 3 Zrotation Wrotation Yrotation'));
    expect(e).toMatchObject({ isBvh: true, field: 'channels' });
    expect(e.message).toBe(
      'Unknown channel "Wrotation": a BVH channel is one of Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation.',
    );
    expect(failure(() => bvh.parseChannels('CHANNELS 3 Zrot Xrot Yrot')).message).toMatch(/Unknown channel "Zrot"/);
  });

  test('an axis twice is an error: each axis has one channel per joint', () => {
    expect(failure(() => bvh.parseChannels('CHANNELS 3 Zrotation Xrotation Zrotation')).message).toBe(
      'Zrotation appears twice: each axis has one channel per joint.',
    );
    expect(failure(() => bvh.parseChannels('Xposition Xposition Zrotation')).message).toMatch(/^Xposition appears twice/);
    expect(failure(() => bvh.parseChannels('zrotation Zrotation')).message).toMatch(/^Zrotation appears twice/);
  });

  test('positions alone give no rotation', () => {
    expect(failure(() => bvh.parseChannels('CHANNELS 3 Xposition Yposition Zposition')).message).toMatch(/no rotation channel/);
  });

  test('hostile text: markup, script, huge input, control and odd Unicode characters are named briefly, never run', () => {
    const cases = [
      '<img src=x onerror=alert(1)>',
      'CHANNELS 3 <script>alert(1)</script> Xrotation Yrotation',
      '"); alert(1); //',
      'Zrotation\u0000Xrotation Yrotation',
      'Ｚrotation Xrotation Yrotation',
      '${process.exit(1)}',
      '__proto__ constructor toString',
      'CHANNELS 999 Zrotation',
      'CHANNELS 99999999999999999999 Zrotation',
    ];
    for (const text of cases) {
      const e = failure(() => bvh.parseChannels(text));
      expect(e.isBvh).toBe(true);
      expect(e.field).toBe('channels');
      expect(e.message.length).toBeLessThan(200);
    }
    expect(failure(() => bvh.parseChannels('Zrotation\u0000Xrotation Yrotation')).message).toMatch(
      /^Unknown channel "Zrotation\uFFFDXrotation"/,
    );
    expect(failure(() => bvh.parseChannels('Zrot\u202Eation')).message).toMatch(/^Unknown channel "Zrot\uFFFDation"/);
    const long = failure(() => bvh.parseChannels(`CHANNELS 3 ${'Zrotation '.repeat(200000)}`));
    expect(long.message).toMatch(/too long/);
    expect(failure(() => bvh.parseChannels(`x${'A'.repeat(5000)}`.slice(0, 900))).message).toMatch(
      /Unknown channel "xAAAAAAAAAAAAAAAAAAAAAAA…"/,
    );
    expect(failure(() => bvh.parseChannels(null)).message).toMatch(/^Paste/);
    expect(failure(() => bvh.parseChannels(undefined)).message).toMatch(/^Paste/);
  });
});

describe('readFrame and jointRotation', () => {
  test('the rotation is R = R_first · R_second · R_third in the channel order, degrees; positions are kept apart', () => {
    const j = bvh.jointRotation(rl, 'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation', '1.5 -2 3e-1 30 -45 60');
    expect(j.seq).toBe('ZXY');
    expect(j.position).toEqual({ Xposition: 1.5, Yposition: -2, Zposition: 0.3 });
    expect(j.degrees).toEqual(['30', '-45', '60']);
    const R = h.mulAll(h.Rz(30 * DEG), h.Rx(-45 * DEG), h.Ry(60 * DEG));
    expect(h.maxDiff(j.analysis.matrix.flat(), R.flat())).toBeLessThan(1e-15);
    expect(j.analysis.euler.seq).toBe('ZXY');
  });

  test('for every order of the three rotation channels, the rotation is RotLab intrinsic of those axes', () => {
    const orders = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'];
    for (const order of orders) {
      const line = `CHANNELS 3 ${[...order].map((a) => `${a}rotation`).join(' ')}`;
      const j = bvh.jointRotation(rl, line, '10 20 -30');
      expect(j.seq).toBe(order);
      const q = rl.quatFromEuler(order, [10 * DEG, 20 * DEG, -30 * DEG]);
      expect(h.maxDiff([j.analysis.quat.w, j.analysis.quat.x, j.analysis.quat.y, j.analysis.quat.z], [q.w, q.x, q.y, q.z])).toBeLessThan(
        1e-15,
      );
      const R = h.mulAll(...[...order].map((a, i) => h.elementary(a, [10, 20, -30][i] * DEG)));
      expect(h.maxDiff(j.analysis.matrix.flat(), R.flat())).toBeLessThan(1e-15);
    }
  });

  test('fewer than three rotation channels: the product of those there are', () => {
    const j = bvh.jointRotation(rl, 'CHANNELS 2 Zrotation Xrotation', '40 25');
    expect(j.seq).toBe('ZXY');
    expect(h.maxDiff(j.analysis.matrix.flat(), h.mul(h.Rz(40 * DEG), h.Rx(25 * DEG)).flat())).toBeLessThan(1e-15);
    const one = bvh.jointRotation(rl, 'Yrotation', '90');
    expect(one.seq).toBe('YXZ');
    expect(h.maxDiff(one.analysis.matrix.flat(), h.Ry(PI / 2).flat())).toBeLessThan(1e-15);
  });

  test('values: white space or commas, the core’s expressions, and a clear message for a wrong count or a bad number', () => {
    const channels = bvh.parseChannels('CHANNELS 3 Zrotation Xrotation Yrotation');
    expect(bvh.readFrame(rl, channels, '90,0,\t0').angles[0]).toBeCloseTo(PI / 2, 15);
    expect(bvh.readFrame(rl, channels, 'pi/2rad 45 0').angles.slice(0, 2)).toEqual([PI / 2, PI / 4]);
    expect(failure(() => bvh.readFrame(rl, channels, '1 2'))).toMatchObject({
      field: 'values',
      message: '3 channels need 3 values, one per channel, in the same order; found 2.',
    });
    expect(failure(() => bvh.readFrame(rl, channels, '1 2 3 4')).message).toMatch(/found 4/);
    expect(failure(() => bvh.readFrame(rl, channels, '')).message).toMatch(/found 0/);
    const bad = failure(() => bvh.readFrame(rl, channels, '10 abc 30'));
    expect(bad.field).toBe('values');
    expect(bad.message).toMatch(/^Value 2 \(Xrotation\): /);
    for (const text of ['1 2 1e400', '1 2 NaN', '1 2 <b>3</b>', '1 2 Infinity', '1 2 1/0', `1 2 ${'9'.repeat(2000)}`]) {
      const e = failure(() => bvh.readFrame(rl, channels, text));
      expect(e).toMatchObject({ isBvh: true, field: 'values' });
      expect(e.message).not.toMatch(/NaN|Infinity(?! )/);
    }
  });

  test('the rotation equals scipy R.from_euler for the same channel order (Zrotation Xrotation Yrotation is ZXY)', () => {
    // A BVH joint as exporters write it, and frames of values for it.
    const line = 'CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation';
    const frames = [
      '0.0 93.5 0.0 -3.2 12.7 88.1',
      '12.1 90.2 -3.3 170.0 -89.9 45.0',
      '0 0 0 0 90 0',
      '0 0 0 -179.5 33.3 -120.25',
      '5 5 5 720 -45 1e-6',
    ];
    const joints = frames.map((f) => bvh.jointRotation(rl, line, f));
    const driver = `
import json, sys
from scipy.spatial.transform import Rotation as R
out = [R.from_euler('ZXY', angles, degrees=True).as_matrix().tolist() for angles in json.load(sys.stdin)]
json.dump(out, sys.stdout)
`;
    const input = frames.map((f) => f.split(' ').slice(3).map(Number));
    const matrices = JSON.parse(String(execFileSync(PYTHON, ['-c', driver], { input: JSON.stringify(input) })));
    joints.forEach((j, i) => {
      expect(j.seq).toBe('ZXY');
      expect(h.maxDiff(j.analysis.matrix.flat(), matrices[i].flat())).toBeLessThan(1e-12);
    });
  });
});

test('every message has its Chinese, with the same placeholders', () => {
  const t = i18n.translator('zh');
  const errors = [
    () => bvh.parseChannels(''),
    () => bvh.parseChannels('x'.repeat(2000)),
    () => bvh.parseChannels('CHANNELS x'),
    () => bvh.parseChannels('CHANNELS 2 Zrotation'),
    () => bvh.parseChannels('Qrotation'),
    () => bvh.parseChannels('Zrotation Zrotation'),
    () => bvh.parseChannels('Xposition'),
    () => bvh.readFrame(rl, ['Zrotation'], 'x'.repeat(2000)),
    () => bvh.readFrame(rl, ['Zrotation'], '1 2'),
    () => bvh.readFrame(rl, ['Zrotation'], 'abc'),
  ];
  for (const f of errors) {
    const e = failure(f);
    expect(e.isBvh).toBe(true);
    const text = t(e.key, e.params);
    expect(text).toMatch(/[\u4e00-\u9fff]/);
    expect(text).not.toMatch(/\{\w+\}/);
  }
  expect([...i18n.missing]).toEqual([]);
});
