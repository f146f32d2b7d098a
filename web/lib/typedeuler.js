// Euler angles as a person gave them (typed into the converter's fields, set
// with the gimbal's sliders, or in a link) next to RotLab's for the same
// rotation (analyze's euler). RotLab's are in its ranges (euler.hpp): θ1 and
// θ3 in (−180°, 180°], θ2 in [−90°, 90°] (Tait-Bryan) or [0°, 180°] (proper
// Euler), and at exact gimbal lock θ3 = 0. So they differ from the typed ones
// in two cases only: the typed angles are outside those ranges (θ2 = 100° for
// ZYX: RotLab gives θ1 ± 180°, 80°, θ3 ± 180°), or they are at lock (another
// split of θ1 and θ3). The page says which, next to the angles it shows.
import { lockWarning } from './gimballock.js';

// Apart by more than rounding. Outside the lock band (1e-7 rad) RotLab's
// angles of the typed rotation are within about eps / 1e-7 ≈ 2e-9 rad of the
// typed ones when those are in range; out of range, some angle moves by π or
// 2π. Inside the band a difference is a split (the lock's case).
const APART = 1e-6;

// typed: {seq, angles} (radians) or null. Returns null (nothing to say: no
// typed angles, another sequence, or the same angles), 'range' or 'split'.
export function typedEulerCase(typed, analysis) {
  if (!typed || !analysis || typed.seq !== analysis.euler.seq) return null;
  const shown = analysis.euler.angles;
  if (!typed.angles.some((x, i) => !(Math.abs(x - shown[i]) <= APART))) return null;
  return lockWarning(analysis) ? 'split' : 'range';
}

// The range of θ2 RotLab's angles keep for `seq`, from the core: [min, max]
// in radians.
export function secondRange(rl, seq) {
  const kind = rl.playground.eulerSequences().find((k) => k.seq === seq);
  return [kind.secondMin, kind.secondMax];
}
