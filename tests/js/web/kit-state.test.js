'use strict';
// Reading a widget's settings (web/kit/state.js) against the wasm core:
// vectors, matrices and quaternions as typed, bad values named, and when a
// host hears of a change. Also the kit's shared names against the core.
const { loadRotLab } = require('../../..');
const { loadWebModules } = require('../web-module.cjs');

const { state, constants } = loadWebModules({ state: 'web/kit/state.js', constants: 'web/kit/constants.js' });
let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});
const t = (text) => text;

test('a vector: three entries as typed, other notations as numbers, a wrong count in words', () => {
  expect(state.readVector('sqrt(2)/2, atan2(1, 2), 0', rl, t)).toEqual(['sqrt(2)/2', 'atan2(1, 2)', '0']);
  expect(state.readVector('[1 0 -2]', rl, t)).toEqual(['1', '0', '-2']);
  expect(() => state.readVector('1,2', rl, t)).toThrow('write a vector as three numbers x,y,z');
  expect(() => state.readVector('1,2,3,4', rl, t)).toThrow('write a vector as three numbers x,y,z');
  // Without a translator (the widgets not yet split), the core's words.
  expect(() => state.readVector('1,2', rl)).toThrow(/expected 3 entries, found 2/);
  // An entry that does not read: the core's message, with its column.
  expect(() => state.readVector('<b>,0,0,0', rl, t)).toThrow(expect.objectContaining({ code: 'PARSE_UNEXPECTED' }));
});

test('a vector of angles: entries read in the unit, and only three of them', () => {
  const read = state.vectorSetting(t, (p) => rl.parseAngle(p, 'deg'));
  expect(read('90, 0, 45deg')).toEqual(['90', '0', '45deg']);
  expect(() => read('[90 0 0]')).toThrow('write a vector as three numbers x,y,z');
});

test('a matrix: three rows of three entries as typed, written back the same way', () => {
  const rows = state.readMatrix('cos(30°),-sin(30°),0; sin(30°),cos(30°),0;0,0,1', rl, t);
  expect(rows[1]).toEqual(['sin(30°)', 'cos(30°)', '0']);
  expect(state.writeMatrix(rows)).toBe('cos(30°),-sin(30°),0;sin(30°),cos(30°),0;0,0,1');
  expect(() => state.readMatrix('1,0,0;0,1,0', rl, t)).toThrow('write a matrix as three rows of three numbers: r;r;r');
  expect(() => state.readMatrix('1,0,0;0,1,0;0,0,1e400', rl, t)).toThrow(expect.objectContaining({ code: expect.any(String) }));
});

test('a quaternion: its order named or the host order, entries as typed; other rotations as numbers', () => {
  expect(state.readQuat('xyzw:0,1,0,cos(pi/8)', rl, 'wxyz')).toEqual({ x: '0', y: '1', z: '0', w: 'cos(pi/8)' });
  expect(state.readQuat('0,1,0,0', rl, 'xyzw')).toEqual({ x: '0', y: '1', z: '0', w: '0' });
  const q = state.readQuat('ZYX:90,0,0', rl, 'wxyz');
  expect(Number(q.w)).toBeCloseTo(Math.SQRT1_2, 15);
  expect(Number(q.z)).toBeCloseTo(Math.SQRT1_2, 15);
  expect(state.writeQuat({ w: '1', x: '0', y: ' 2', z: '0' }, 'xyzw')).toBe('xyzw:0,2,0,1');
  expect(state.rotvecText(rl, { w: 'cos(pi/4)', x: '0', y: '0', z: 'sin(pi/4)' }, true)).toBe('rotvec:0,0,90');
});

test('readSettings: absent keys give undefined, bad ones are named in the language asked', () => {
  const s = state.readSettings({ state: new URLSearchParams('a=1&b=zz&rad'), lang: 'zh', order: 'xyzw' });
  expect(s.read('c', () => 1)).toBeUndefined();
  expect(s.read('b', (x) => rl.parseNumber(x))).toBeUndefined();
  expect(s.ignored).toHaveLength(1);
  expect(s.ignored[0]).toMatch(/^b：/);
  expect(s.degrees).toBe(false);
  expect(s.comps).toEqual(['x', 'y', 'z', 'w']);
});

test('widgetState: changed() tells the host only when the pairs differ from the last ones', () => {
  let calls = 0;
  const s = state.widgetState({ onState: () => (calls += 1) });
  s.changed([['a', '1']]);
  s.changed([['a', '1']]);
  expect(calls).toBe(0);
  s.changed([['a', '2']]);
  expect(calls).toBe(1);
  s.notify();
  expect(calls).toBe(2);
});

test("the kit lists the core's 12 intrinsic sequences", () => {
  const core = rl.playground
    .eulerSequences()
    .filter((s) => s.intrinsic)
    .map((s) => s.seq);
  expect([...constants.SEQUENCES].sort()).toEqual(core.sort());
  expect(constants.quatComps('xyzw')).toEqual(['x', 'y', 'z', 'w']);
  expect(constants.quatComps('anything')).toEqual(['w', 'x', 'y', 'z']);
});
