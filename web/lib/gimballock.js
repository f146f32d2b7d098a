// What the page says about gimbal lock, from the core's GIMBAL_LOCK warning
// (contract v1.2). At exact lock (params.exact: the second angle at its
// singular value to working precision) the split of the first and third
// angle is not unique and the third is 0; elsewhere in the 1e-7 rad band the
// angles are the only ones that reproduce the rotation, but ill-conditioned:
// a tiny change of the rotation moves the first and third a lot while their
// sum (params.sum) or difference stays.
//
// Why the sum or the difference: at lock the second rotation brings the
// first and third axes onto one line, in world axes (for intrinsic ABC,
// R = R_A(θ1) R_B(θ2) R_C(θ3), the third axis R_A R_B e_C; for extrinsic abc,
// R = R_C(θ3) R_B(θ2) R_A(θ1), the first axis R_C R_B e_A). When
// R_B(θ2) e_C = s e_A, R_B(θ2) R_C(θ3) = R_A(s θ3) R_B(θ2), so
// R = R_A(θ1 + s θ3) R_B(θ2): pointing the same way (s = +1) the sum stays,
// pointing opposite ways (s = −1) the difference. For proper Euler sequences
// s = +1 at θ2 = 0 and −1 at 180°; for Tait-Bryan ones s flips between +90°
// and −90°, and which sign has +1 depends on the sequence (intrinsic XYZ at
// +90°, ZYX at −90°). params.sum is the core's answer; the page never
// tabulates it (tests/e2e/gimbal-lock-direction.test.js checks all 48 locks
// against the axes' dot product).
import { registerZh } from './i18n.js';

registerZh({ 'the sum': '和', 'the difference': '差' });

// The GIMBAL_LOCK warning of an analysis, or null.
export const lockWarning = (analysis) => ((analysis && analysis.warnings) || []).find((w) => w.code === 'GIMBAL_LOCK') || null;

// "the sum" or "the difference", in the language of t: what stays.
export const combination = (warning, t) => (warning.params.sum ? t('the sum') : t('the difference'));

// Whether the first and third axes point the same way at this lock (then the
// sum stays) or opposite ways (the difference).
export const sameWay = (warning) => Boolean(warning.params.sum);

// What stays, as a formula the same in every language.
export const formula = (warning) => (sameWay(warning) ? 'θ1 + θ3' : 'θ1 − θ3');

// The lock shown in motion: the ring of θ1 turns by +amount and back, a
// pause, then the ring of θ3 by +amount or −amount and back, the sign that
// moves the object the same way (+ where the axes point the same way).
// Angles in radians; times in ms.
export function lockDemo(angles, same, amount, { turn = 2400, pause = 700 } = {}) {
  const phases = [
    { index: 0, delta: amount, start: 0, duration: turn },
    { index: 2, delta: same ? amount : -amount, start: turn + pause, duration: turn },
  ];
  return { angles: [...angles], phases, end: 2 * turn + pause };
}

// How far into its turn a phase is at fraction f of it: out and back, easing
// in and out (smoothstep), 1 at the middle.
function bump(f) {
  const s = f < 0.5 ? 2 * f : 2 - 2 * f;
  return s * s * (3 - 2 * s);
}

// The demo at `elapsed` ms: the angles to draw and which phase runs (0: the
// first ring, 1: the third, null between and after); done at the end, where
// the angles are the ones it started from.
export function demoAt(demo, elapsed) {
  for (let i = 0; i < demo.phases.length; i++) {
    const p = demo.phases[i];
    if (elapsed < p.start || elapsed >= p.start + p.duration) continue;
    const angles = [...demo.angles];
    angles[p.index] += p.delta * bump((elapsed - p.start) / p.duration);
    return { angles, phase: i, done: false };
  }
  return { angles: [...demo.angles], phase: null, done: elapsed >= demo.end };
}
