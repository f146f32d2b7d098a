'use strict';
// The warnings of rl.playground's functions (the lecture widgets).
// Sentences: js/messages/playground.cjs. Param types as in
// wire/codes/arguments.cjs.

module.exports = {
  codes: {
    // vectorInfo
    ZERO_VECTOR: { warning: true, params: { a: 'bool', b: 'bool' } },
    PARALLEL: { warning: true, params: {} },
    OPPOSITE: { warning: true, params: {} },
    // skewAxis
    MATRIX_NOT_ROTATION: { warning: true, params: { error: 'num', determinant: 'num', sumOfSquares: 'num' } },
    SKEW_ZERO: { warning: true, params: { halfTurn: 'bool' } },
    NEAR_HALF_TURN: { warning: true, params: { sinAngle: 'num', tolerance: 'angle' } },
    // so3Log, angularVelocity
    LOG_HALF_TURN: { warning: true, params: { tolerance: 'angle' } },
    VELOCITY_HALF_TURN: { warning: true, params: { tolerance: 'angle' } },
    // swingTwist
    TWIST_UNDEFINED: { warning: true, params: {} },
    TWIST_NEAR_UNDEFINED: { warning: true, params: { tolerance: 'angle', sensitivity: 'num' } },
  },
};
