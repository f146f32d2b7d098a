'use strict';
// The wire between the C++ core and JavaScript, described once.
//
// scripts/gen-wire.mjs reads this file (and wire/codes/*.cjs) and writes
// everything that follows from it: the C++ exports that read the arguments
// and write the results (cpp/bindings/wire.gen.cpp), the message codes and
// their typed makers (cpp/rotlab/codes.gen.hpp), the JavaScript functions
// that check each argument's shape, write it, call the export and read the
// result (js/wire.gen.cjs), and their types (js/wire.gen.d.ts). `npm test`
// fails when a generated file is older than this description.
//
// Argument kinds (JavaScript shape → what the core gets):
//   num        a number                      → double
//   vec3       [x, y, z]                     → Vec3
//   quat       {w, x, y, z}                  → Quat
//   mat3       [[..], [..], [..]] row-major  → Mat3
//   seq        one of `sequences`            → std::string_view (its name)
//   method     one of `methods`              → std::string_view
//   text       a string                      → std::string_view (UTF-8)
//   unit       'deg' or 'rad'                → std::string_view
//   order      'wxyz' or 'xyzw'              → std::string_view
//   arc        'shorter' or 'longer'         → std::string_view
//   input      analyze's {matrix} | {quat} | {euler: {seq, angles}} |
//              {axisAngle: {axis, angle}} | {rotvec}  → RotationInput
// An argument is [name, kind] or [name, kind, default]; an argument whose
// kind is an object is an options object ({} when left out) whose fields
// are [kind, default] (no default: optional, the core gets its own default).
//
// Result kinds: num, bool, vec3, quat, mat3, seq, rotationInput (what
// analyze takes, as parseRotation returns it), a struct of `structs` (C++
// members of the same names unless `cpp` says how to write one), `warnings`
// (a list of messages, see wire/codes, last in a struct), `list:<kind>` (a
// std::vector of any length of one of these kinds, as a result or a field;
// an item holds no list itself).
// A field kind ending in '?' is left out of the object when the core says
// it is absent; ending in '|null' it is null then.

const sequences = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];

module.exports = {
  // Euler sequences, intrinsic (upper case) then extrinsic: the order of the
  // wire's sequence numbers.
  sequences: [...sequences, ...sequences.map((s) => s.toLowerCase())],
  methods: ['matrix-lerp', 'euler-lerp', 'rotvec-lerp', 'rotvec-offset', 'quat-lerp', 'nlerp', 'slerp'],
  units: ['deg', 'rad'],
  orders: ['wxyz', 'xyzw'],
  arcs: ['shorter', 'longer'],

  structs: {
    euler: { cpp: 'EulerAngles', fields: { angles: 'vec3', gimbalLock: 'bool' } },
    axisAngle: { cpp: 'AxisAngle', fields: { axis: 'vec3', angle: 'num' } },
    check: { cpp: 'MatrixCheck', fields: { determinant: 'num', orthogonalityError: 'num', isRotation: 'bool' } },
    interpolated: {
      cpp: 'Interpolated',
      fields: { matrix: 'mat3', isRotation: 'bool', norm: ['num?', 'v.hasNorm', 'v.norm'] },
    },
    analysis: {
      cpp: 'Analysis',
      fields: {
        matrix: 'mat3',
        quat: 'quat',
        euler: ['reportedEuler', 'wire::ReportedEuler{v.seq, v.euler}'],
        axisAngle: 'axisAngle',
        rotvec: 'vec3',
        warnings: 'warnings',
      },
    },
    reportedEuler: {
      cpp: 'wire::ReportedEuler',
      fields: { seq: 'seq', angles: ['vec3', 'v.euler.angles'], gimbalLock: ['bool', 'v.euler.gimbalLock'] },
    },
    steps: {
      cpp: 'RodriguesSteps',
      fields: { axis: 'vec3', parallel: 'vec3', perpendicular: 'vec3', kCrossV: 'vec3', turned: 'vec3', result: 'vec3' },
    },
    curveSample: {
      cpp: 'CurveSample',
      fields: {
        t: 'num',
        matrix: ['mat3', 'v.at.matrix'],
        isRotation: ['bool', 'v.at.isRotation'],
        norm: ['num', 'v.at.norm'],
        determinant: 'num',
        orthogonalityError: 'num',
        angularSpeed: 'num',
        point: 'vec3',
      },
    },
    vectorInfo: {
      doc: 'Any finite a, b (zero allowed, with the warning ZERO_VECTOR); crossNorm is ‖a × b‖.',
      cpp: 'VectorInfo',
      fields: {
        dot: 'num',
        cross: 'vec3',
        crossNorm: 'num',
        normA: 'num',
        normB: 'num',
        angle: 'num',
        projection: 'vec3',
        rejection: 'vec3',
        warnings: 'warnings',
      },
    },
    skewAxis: {
      doc: 'The axis and angle read off R − Rᵀ and the trace; m any finite matrix (MATRIX_NOT_ROTATION warns, no error).',
      cpp: 'SkewAxis',
      fields: {
        skew: 'mat3',
        vector: 'vec3',
        sinAngle: 'num',
        cosAngle: 'num',
        angle: 'num',
        axis: ['vec3|null', 'v.hasAxis', 'v.axis'],
        warnings: 'warnings',
      },
    },
    so3Log: {
      doc: 'log of a rotation matrix (m must be one): rotvec of length in [0, π] and hat = [rotvec]×.',
      cpp: 'So3Log',
      fields: { rotvec: 'vec3', hat: 'mat3', warnings: 'warnings' },
    },
    angularVelocity: {
      doc: 'The constant angular velocity turning q0 into q1 in time dt (finite, > 0), along the shorter arc.',
      cpp: 'AngularVelocity',
      fields: { world: 'vec3', body: 'vec3', angle: 'num', warnings: 'warnings' },
    },
    swingTwist: {
      doc: 'q/|q| = swing twist, twist about axis (non-zero), swing about an axis perpendicular to it.',
      cpp: 'SwingTwist',
      fields: { swing: 'quat', twist: 'quat', twistAngle: 'num', swingAngle: 'num', warnings: 'warnings' },
    },
    rotvecLerp: { cpp: 'RotvecLerp', fields: { componentWise: 'vec3', offset: 'vec3', apart: 'num' } },
    rotvecPath: { cpp: 'RotvecPath', fields: { turned: 'num', speedMin: 'num', speedMax: 'num', points: 'list:vec3' } },
    rotvecPaths: { cpp: 'RotvecPaths', fields: { probe: 'vec3', componentWise: 'rotvecPath', offset: 'rotvecPath' } },
    sequenceInfo: {
      cpp: 'SequenceInfo',
      fields: {
        seq: 'seq',
        intrinsic: 'bool',
        properEuler: 'bool',
        lockAngle: 'num',
        otherLock: 'num',
        secondMin: 'num',
        secondMax: 'num',
      },
    },
  },

  // Contract v1.2, in the order of ../shared/api.md.
  functions: {
    matrixFromQuat: { args: [['q', 'quat']], result: 'mat3' },
    quatFromMatrix: {
      doc: 'm must be a rotation (‖mᵀm − I‖_F ≤ 1e-6, det > 0); the result has w ≥ 0.',
      args: [['m', 'mat3']],
      result: 'quat',
    },
    matrixFromEuler: {
      args: [
        ['seq', 'seq'],
        ['angles', 'vec3'],
      ],
      result: 'mat3',
    },
    eulerFromMatrix: {
      doc: 'First and third angle in (−π, π]; second in [−π/2, π/2] (Tait-Bryan) or [0, π] (proper Euler); gimbalLock within 1e-7 rad of lock (contract v1.2: the angles still reproduce the rotation, the third is 0 only at lock to working precision).',
      args: [
        ['m', 'mat3'],
        ['seq', 'seq'],
      ],
      result: 'euler',
    },
    quatFromEuler: {
      args: [
        ['seq', 'seq'],
        ['angles', 'vec3'],
      ],
      result: 'quat',
    },
    eulerFromQuat: {
      doc: 'As eulerFromMatrix.',
      args: [
        ['q', 'quat'],
        ['seq', 'seq'],
      ],
      result: 'euler',
    },
    matrixFromAxisAngle: {
      args: [
        ['axis', 'vec3'],
        ['angle', 'num'],
      ],
      result: 'mat3',
    },
    axisAngleFromMatrix: { args: [['m', 'mat3']], result: 'axisAngle' },
    quatFromAxisAngle: {
      args: [
        ['axis', 'vec3'],
        ['angle', 'num'],
      ],
      result: 'quat',
    },
    axisAngleFromQuat: { args: [['q', 'quat']], result: 'axisAngle' },
    quatFromRotvec: { args: [['v', 'vec3']], result: 'quat' },
    rotvecFromQuat: { doc: 'Length in [0, π].', args: [['q', 'quat']], result: 'vec3' },
    matrixFromRotvec: { args: [['v', 'vec3']], result: 'mat3' },
    rotvecFromMatrix: { args: [['m', 'mat3']], result: 'vec3' },

    rotateVector: {
      args: [
        ['q', 'quat'],
        ['v', 'vec3'],
      ],
      result: 'vec3',
    },
    quatMultiply: {
      doc: 'a b: b applied first, then a. Raw quaternions.',
      args: [
        ['a', 'quat'],
        ['b', 'quat'],
      ],
      result: 'quat',
    },
    quatConjugate: { args: [['q', 'quat']], result: 'quat' },
    quatInverse: { doc: 'q* / |q|² for any non-zero q.', args: [['q', 'quat']], result: 'quat' },
    quatNormalize: { args: [['q', 'quat']], result: 'quat' },
    rotationBetween: {
      doc: 'The minimal rotation taking direction a to direction b; a half turn for opposite directions.',
      args: [
        ['a', 'vec3'],
        ['b', 'vec3'],
      ],
      result: 'quat',
    },
    rodrigues: {
      args: [
        ['axis', 'vec3'],
        ['angle', 'num'],
        ['v', 'vec3'],
      ],
      result: 'vec3',
    },

    checkMatrix: { doc: 'Any finite 3×3.', args: [['m', 'mat3']], result: 'check' },
    nearestRotation: {
      doc: 'The rotation closest to m in the Frobenius norm (det +1, also when det m ≤ 0).',
      args: [['m', 'mat3']],
      result: 'mat3',
    },

    slerp: {
      doc: 'Shorter arc, constant angular speed.',
      args: [
        ['q0', 'quat'],
        ['q1', 'quat'],
        ['t', 'num'],
      ],
      result: 'quat',
    },
    nlerp: {
      args: [
        ['q0', 'quat'],
        ['q1', 'quat'],
        ['t', 'num'],
      ],
      result: 'quat',
    },
    interpolate: {
      doc: "options.arc 'longer' sends the quaternion methods and the rotation-vector offset the long way round.",
      args: [
        ['method', 'method'],
        ['q0', 'quat'],
        ['q1', 'quat'],
        ['t', 'num'],
        ['seq', 'seq', 'XYZ'],
        ['options', { arc: ['arc', 'shorter'] }],
      ],
      result: 'interpolated',
    },

    parseNumber: {
      args: [
        ['text', 'text'],
        ['options', { unit: ['unit', 'rad'] }],
      ],
      result: 'num',
    },
    parseVector: {
      args: [
        ['text', 'text'],
        ['options', { unit: ['unit', 'rad'] }],
      ],
      result: 'vec3',
    },
    parseMatrix: {
      args: [
        ['text', 'text'],
        ['options', { unit: ['unit', 'rad'] }],
      ],
      result: 'mat3',
    },
    parseAngle: {
      doc: 'unit is the unit of a plain number; a deg / ° / rad suffix overrides it. Returns radians.',
      args: [
        ['text', 'text'],
        ['unit', 'unit'],
      ],
      result: 'num',
    },

    parseRotation: {
      doc: "The link notation (ZYX:72,45,60, quat:w,x,y,z, rotvec:, axis:x,y,z:angle, matrix:) or pasted scipy, three.js, GLM, Eigen, numpy or MATLAB code, as the input of analyze (angles in radians); unit is the unit of the link notation's angles, order its quaternion's; code follows its own language's.",
      args: [
        ['text', 'text'],
        ['options', { unit: ['unit', 'deg'], order: ['order', 'wxyz'] }],
      ],
      result: 'rotationInput',
    },
    analyze: {
      doc: 'options.digits: the significant digits typed (the fewest among the entries), for ROUNDED_ROTATION and NOT_UNIT (v1.2).',
      args: [
        ['input', 'input'],
        ['options', { seq: ['seq', 'XYZ'], digits: ['num'] }],
      ],
      result: 'analysis',
    },
  },

  // rl.playground: what the page's widgets need beyond the contract.
  playground: {
    interpolationCurve: {
      doc: "samples evenly spaced t in [0, 1] (default 121, an integer from 2 to 100000); seq the Euler sequence of euler-lerp (default 'XYZ'); longerArc (default false) sends the quaternion methods and the rotation-vector offset the long way round; point (default [1, 0, 0]) is turned by each sample.",
      args: [
        ['method', 'method'],
        ['q0', 'quat'],
        ['q1', 'quat'],
        ['options', { samples: ['num', 121], seq: ['seq', 'XYZ'], longerArc: ['bool', false], point: ['vec3', [1, 0, 0]] }],
      ],
      result: 'list:curveSample',
    },
    rodriguesSteps: {
      args: [
        ['axis', 'vec3'],
        ['angle', 'num'],
        ['v', 'vec3'],
      ],
      result: 'steps',
    },
    objectToWorld: {
      args: [
        ['r', 'quat'],
        ['t', 'vec3'],
        ['p', 'vec3'],
      ],
      result: 'vec3',
    },
    worldToObject: {
      args: [
        ['r', 'quat'],
        ['t', 'vec3'],
        ['p', 'vec3'],
      ],
      result: 'vec3',
    },
    vectorInfo: {
      args: [
        ['a', 'vec3'],
        ['b', 'vec3'],
      ],
      result: 'vectorInfo',
    },
    skewAxis: { args: [['m', 'mat3']], result: 'skewAxis' },
    quatExp: {
      doc: 'exp of the pure quaternion (0, v): (cos|v|, sin|v| v/|v|); exactly {w: 1, x: 0, y: 0, z: 0} at v = 0.',
      args: [['v', 'vec3']],
      result: 'quat',
    },
    quatLog: {
      doc: 'The vector part of log(q/|q|), of q as given (not of its w ≥ 0 representative): length in [0, π], half the rotation angle.',
      args: [['q', 'quat']],
      result: 'vec3',
    },
    so3Exp: {
      doc: 'exp: so(3) → SO(3), Rodrigues; the same as matrixFromRotvec.',
      args: [['r', 'vec3']],
      result: 'mat3',
    },
    so3Log: { args: [['m', 'mat3']], result: 'so3Log' },
    angularVelocity: {
      args: [
        ['q0', 'quat'],
        ['q1', 'quat'],
        ['dt', 'num'],
      ],
      result: 'angularVelocity',
    },
    swingTwist: {
      args: [
        ['q', 'quat'],
        ['axis', 'vec3'],
      ],
      result: 'swingTwist',
    },
    rotvecLerp: {
      doc: "The lecture's two ways of interpolating rotation vectors at t, and apart, the angle between their rotations (in [0, π]).",
      args: [
        ['r0', 'vec3'],
        ['r1', 'vec3'],
        ['t', 'num'],
      ],
      result: 'rotvecLerp',
    },
    rotvecPaths: {
      doc: 'Both ways of rotvecLerp over the whole path, at samples evenly spaced t in [0, 1] (default 129, an integer from 2 to 100000): for each the angle turned in total, the least and greatest angular speed (angle per unit t), and the path of probe, a unit vector perpendicular to the axis of R1 R0ᵀ.',
      args: [
        ['r0', 'vec3'],
        ['r1', 'vec3'],
        ['options', { samples: ['num', 129] }],
      ],
      result: 'rotvecPaths',
    },
    eulerSequences: {
      doc: 'The 24 sequences, intrinsic XYZ … ZYZ then extrinsic xyz … zyz, with their kinds: lockAngle (π/2 or 0) and otherLock (−π/2 or π) are where the second angle locks, [secondMin, secondMax] the range the core returns it in.',
      args: [],
      result: 'list:sequenceInfo',
    },
  },
};
