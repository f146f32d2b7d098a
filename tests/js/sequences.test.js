'use strict';
// rl.playground.eulerSequences: the 24 sequences with their kinds, as the
// gimbal lists them, against the strings themselves and the core's own
// lock test.

const { loadRotLab } = require('../..');
const h = require('./helpers');

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

test('lists all 24 sequences, intrinsic then extrinsic, each once', () => {
  const list = rl.playground.eulerSequences();
  expect(list.map((s) => s.seq)).toEqual(h.ALL_SEQS);
  expect(new Set(list.map((s) => s.seq)).size).toBe(24);
});

test.each(h.ALL_SEQS)('%s: its kinds are what the string says', (seq) => {
  const info = rl.playground.eulerSequences().find((s) => s.seq === seq);
  expect(info.intrinsic).toBe(h.isIntrinsic(seq));
  expect(info.properEuler).toBe(h.isProper(seq));
  expect(info.lockAngle).toBe(info.properEuler ? 0 : Math.PI / 2);
  expect(info.otherLock).toBe(info.properEuler ? Math.PI : -Math.PI / 2);
  expect([info.secondMin, info.secondMax]).toEqual(info.properEuler ? [0, Math.PI] : [-Math.PI / 2, Math.PI / 2]);
});

test.each(h.ALL_SEQS)('%s: the core reports gimbal lock at both lock angles, and not between them', (seq) => {
  const info = rl.playground.eulerSequences().find((s) => s.seq === seq);
  for (const lock of [info.lockAngle, info.otherLock]) {
    const m = rl.matrixFromEuler(seq, [0.3, lock, 0.2]);
    expect(rl.eulerFromMatrix(m, seq).gimbalLock).toBe(true);
  }
  const m = rl.matrixFromEuler(seq, [0.3, (info.secondMin + info.secondMax) / 2, 0.2]);
  expect(rl.eulerFromMatrix(m, seq).gimbalLock).toBe(false);
});

test('takes no arguments and ignores extra ones', () => {
  expect(rl.playground.eulerSequences(1, 2)).toHaveLength(24);
});
