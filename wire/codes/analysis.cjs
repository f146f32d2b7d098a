'use strict';
// The warnings of analyze (contract v1.2): {code, params, message}, params
// as listed here (angles in radians). Sentences: js/messages/analysis.cjs.
// Param types as in wire/codes/arguments.cjs.

module.exports = {
  codes: {
    // distance: δ, the rotation's own middle angle's distance from the
    // singular value; second: the second angle returned; angles: the angles
    // returned, other: another triple of the same rotation; sum: whether the
    // sum (else the difference) of the first and third angle is what is
    // determined, that is whether the first and third axes, which the
    // second rotation brings onto one line, point the same way (else
    // opposite ways; web/lib/gimballock.js says why).
    // exact: the second angle is at its singular value to working precision,
    // where the split is not unique and the third angle is 0 (contract v1.2).
    GIMBAL_LOCK: {
      warning: true,
      params: {
        seq: 'seq',
        distance: 'angle',
        tolerance: 'angle',
        second: 'angle',
        angles: 'vec3',
        other: 'vec3',
        sum: 'bool',
        exact: 'bool',
      },
    },
    NEAR_GIMBAL_LOCK: {
      warning: true,
      params: { seq: 'seq', distance: 'angle', margin: 'angle', second: 'angle', singular: 'angle' },
    },
    AXIS_UNDEFINED: { warning: true, params: { angle: 'angle', tolerance: 'angle' } },
    AXIS_SIGN_AMBIGUOUS: { warning: true, params: { angle: 'angle', tolerance: 'angle' } },
    NOT_ORTHOGONAL: { warning: true, params: { error: 'num', tolerance: 'num' } },
    ROUNDED_ROTATION: { warning: true, params: { error: 'num', digits: 'int', tolerance: 'num' } },
    REFLECTION: { warning: true, params: { determinant: 'num' } },
    NOT_UNIT: { warning: true, params: { norm: 'num', tolerance: 'num' } },
  },
};
