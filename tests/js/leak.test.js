'use strict';
// Contract v1: "An error never aborts or corrupts the module: the next valid
// call works." 100,000 bad calls in a row, of mixed kinds, must leave the
// module giving right answers and its memory (the wasm heap) grown by less
// than 1 MB.
//
// The API object does not expose the module's memory, so this suite catches
// the WebAssembly.Memory when the module is instantiated. Two measures:
//  - memory.buffer.byteLength, which only grows once the free heap (about
//    11 MB of the initial 16 MB) is used up, so it sees only large leaks;
//  - the heap's high-water mark, the last non-zero byte of memory: memory
//    above it has never been written, and a leaked block is carved from
//    there, so it moves with every leaked byte once warm-up has touched
//    what the calls need temporarily.

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI, Q } = h;
const S = Math.SQRT1_2;
const MB = 1 << 20;
const BAD_CALLS = 100000;

let rl;
let memory;

beforeAll(async () => {
  const instantiate = WebAssembly.instantiate;
  WebAssembly.instantiate = async function (...args) {
    const result = await instantiate.apply(this, args);
    const instance = result.instance || result;
    memory = Object.values(instance.exports).find((e) => e instanceof WebAssembly.Memory);
    return result;
  };
  try {
    rl = await loadRotLab();
  } finally {
    WebAssembly.instantiate = instantiate;
  }
});

// Offset just past the last non-zero byte of the module's memory.
function highWaterMark() {
  const words = new BigUint64Array(memory.buffer);
  let i = words.length - 1;
  while (i >= 0 && words[i] === 0n) i--;
  return (i + 1) * 8;
}

const longText = '1 '.repeat(600) + '*';
const longSeq = 'X'.repeat(1000);
const deep = '('.repeat(1000) + '1' + ')'.repeat(1000);
const BAD = [
  () => rl.matrixFromQuat(Q(NaN, 0, 0, 0)),
  () => rl.axisAngleFromQuat(Q(0, 0, 0, 0)),
  () => rl.eulerFromQuat(Q(1, 0, 0, 0), 'xYz'),
  () => rl.eulerFromMatrix(h.I3(), longSeq),
  () => rl.quatFromMatrix(h.diag(2, 2, 2)),
  () => rl.rotvecFromMatrix(h.diag(1, 1, -1)),
  () => rl.matrixFromEuler('XYZ', [0, Infinity, 0]),
  () => rl.rotationBetween([0, 0, 0], [1, 0, 0]),
  () => rl.slerp(Q(1, 0, 0, 0), Q(0, 0, 0, 0), 0.5),
  () => rl.interpolate('bogus', Q(1, 0, 0, 0), Q(S, 0, 0, S), 0.5),
  () => rl.analyze({ quat: Q(0, 0, 0, 0) }),
  () => rl.analyze({ euler: { seq: 'XYZW', angles: [0, 0, 0] } }),
  () => rl.analyze({}),
  () => rl.matrixFromQuat(null),
  () => rl.parseNumber('1 + * 2'),
  () => rl.parseNumber('1e400'),
  () => rl.parseNumber('1/0'),
  () => rl.parseNumber(deep),
  () => rl.parseVector(longText),
  () => rl.parseMatrix('1 2 3\r\n4 5 $\r\n7 8 9'),
  () => rl.parseAngle('90', 'degrees'),
];

function badCalls(n) {
  let errors = 0;
  for (let i = 0; i < n; i++) {
    try {
      BAD[i % BAD.length]();
    } catch (e) {
      if (e instanceof Error) errors++;
    }
  }
  return errors;
}

// A spread of valid calls with known answers.
function expectRightAnswers() {
  expect(rl.matrixFromQuat(Q(S, 0, 0, S))).toBeNear(
    [
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ],
    1e-15,
  );
  const m = h.eulerMatrix('ZYX', [0.3, -0.4, 1.1]);
  expect(rl.eulerFromMatrix(m, 'ZYX')).toEqual({ angles: expect.anything(), gimbalLock: false });
  expect(rl.eulerFromMatrix(m, 'ZYX').angles).toBeNear([0.3, -0.4, 1.1], 1e-13);
  expect(rl.quatFromEuler('xyz', [0.3, -0.4, 1.1])).toBeNear(h.canonical(h.eulerQuat('xyz', [0.3, -0.4, 1.1])), 1e-14);
  expect(rl.axisAngleFromQuat(h.qAxisAngle([1, -2, 3], 0.9)).angle).toBeNear(0.9, 1e-14);
  expect(rl.slerp(Q(1, 0, 0, 0), Q(S, 0, 0, S), 0.5)).toBeNear(Q(Math.cos(PI / 8), 0, 0, Math.sin(PI / 8)), 1e-15);
  expect(rl.parseMatrix('1 2 3; 4 5 6; 7 8 10')).toEqual([
    [1, 2, 3],
    [4, 5, 6],
    [7, 8, 10],
  ]);
  expect(rl.parseNumber('(45+45)deg')).toBeNear(PI / 2, 1e-15);
  expect(rl.parseAngle('pi/2 rad', 'deg')).toBeNear(PI / 2, 1e-15);
  const a = rl.analyze({ axisAngle: { axis: [0, 0, 1], angle: PI } });
  expect(a.warnings.map((w) => w.code)).toEqual(['AXIS_SIGN_AMBIGUOUS']);
  expect(rl.interpolate('quat-lerp', Q(1, 0, 0, 0), Q(S, 0, 0, S), 0.5).norm).toBeNear(Math.cos(PI / 8), 1e-15);
}

describe('100,000 bad calls in a row', () => {
  let before;

  beforeAll(() => {
    expect(memory).toBeInstanceOf(WebAssembly.Memory);
    // Warm-up: let every path make its one-off allocations first.
    badCalls(BAD.length * 200);
    expectRightAnswers();
    before = { bytes: memory.buffer.byteLength, mark: highWaterMark() };
  });

  test('every one throws an Error', () => {
    expect(badCalls(BAD_CALLS)).toBe(BAD_CALLS);
  });

  test('then valid calls still give the right answers', () => {
    expectRightAnswers();
  });

  test('and errors still carry their own messages', () => {
    expect(() => rl.matrixFromQuat(Q(NaN, 0, 0, 0))).toThrow(/\bq\b/);
    expect(() => rl.eulerFromQuat(Q(1, 0, 0, 0), 'xYz')).toThrow(/\bseq\b/);
    expect(() => rl.parseNumber('2 $ 3')).toThrow(/column 3\b/);
  });

  test('the wasm memory did not grow by 1 MB', () => {
    expect(memory.buffer.byteLength - before.bytes).toBeLessThan(MB);
  });

  test("the heap's high-water mark moved by less than 1 MB", () => {
    expect(highWaterMark() - before.mark).toBeLessThan(MB);
  });

  test('(the high-water mark does see heap use: a 2 MB text moves it)', () => {
    const mark = highWaterMark();
    expect(() => rl.parseNumber(' '.repeat(2 * MB) + '$')).toThrow(Error);
    expect(highWaterMark() - mark).toBeGreaterThan(MB);
    expectRightAnswers();
  });
});
