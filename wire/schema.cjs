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
// Result kinds: num, bool, vec3, quat, mat3, seq, a struct of `structs` (C++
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
    so3Log: { cpp: 'So3Log', fields: { rotvec: 'vec3', hat: 'mat3', warnings: 'warnings' } },
    angularVelocity: {
      cpp: 'AngularVelocity',
      fields: { world: 'vec3', body: 'vec3', angle: 'num', warnings: 'warnings' },
    },
    swingTwist: {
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
    quatFromMatrix: { args: [['m', 'mat3']], result: 'quat' },
    matrixFromEuler: { args: [['seq', 'seq'], ['angles', 'vec3']], result: 'mat3' },
    eulerFromMatrix: { args: [['m', 'mat3'], ['seq', 'seq']], result: 'euler' },
    quatFromEuler: { args: [['seq', 'seq'], ['angles', 'vec3']], result: 'quat' },
    eulerFromQuat: { args: [['q', 'quat'], ['seq', 'seq']], result: 'euler' },
    matrixFromAxisAngle: { args: [['axis', 'vec3'], ['angle', 'num']], result: 'mat3' },
    axisAngleFromMatrix: { args: [['m', 'mat3']], result: 'axisAngle' },
    quatFromAxisAngle: { args: [['axis', 'vec3'], ['angle', 'num']], result: 'quat' },
    axisAngleFromQuat: { args: [['q', 'quat']], result: 'axisAngle' },
    quatFromRotvec: { args: [['v', 'vec3']], result: 'quat' },
    rotvecFromQuat: { args: [['q', 'quat']], result: 'vec3' },
    matrixFromRotvec: { args: [['v', 'vec3']], result: 'mat3' },
    rotvecFromMatrix: { args: [['m', 'mat3']], result: 'vec3' },

    rotateVector: { args: [['q', 'quat'], ['v', 'vec3']], result: 'vec3' },
    quatMultiply: { args: [['a', 'quat'], ['b', 'quat']], result: 'quat' },
    quatConjugate: { args: [['q', 'quat']], result: 'quat' },
    quatInverse: { args: [['q', 'quat']], result: 'quat' },
    quatNormalize: { args: [['q', 'quat']], result: 'quat' },
    rotationBetween: { args: [['a', 'vec3'], ['b', 'vec3']], result: 'quat' },
    rodrigues: { args: [['axis', 'vec3'], ['angle', 'num'], ['v', 'vec3']], result: 'vec3' },

    checkMatrix: { args: [['m', 'mat3']], result: 'check' },
    nearestRotation: { args: [['m', 'mat3']], result: 'mat3' },

    slerp: { args: [['q0', 'quat'], ['q1', 'quat'], ['t', 'num']], result: 'quat' },
    nlerp: { args: [['q0', 'quat'], ['q1', 'quat'], ['t', 'num']], result: 'quat' },
    interpolate: {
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

    parseNumber: { args: [['text', 'text'], ['options', { unit: ['unit', 'rad'] }]], result: 'num' },
    parseVector: { args: [['text', 'text'], ['options', { unit: ['unit', 'rad'] }]], result: 'vec3' },
    parseMatrix: { args: [['text', 'text'], ['options', { unit: ['unit', 'rad'] }]], result: 'mat3' },
    parseAngle: { args: [['text', 'text'], ['unit', 'unit']], result: 'num' },

    analyze: {
      args: [['input', 'input'], ['options', { seq: ['seq', 'XYZ'], digits: ['num'] }]],
      result: 'analysis',
    },
  },

  // rl.playground: what the page's widgets need beyond the contract.
  playground: {
    interpolationCurve: {
      args: [
        ['method', 'method'],
        ['q0', 'quat'],
        ['q1', 'quat'],
        ['options', { samples: ['num', 121], seq: ['seq', 'XYZ'], longerArc: ['bool', false], point: ['vec3', [1, 0, 0]] }],
      ],
      result: 'list:curveSample',
    },
    rodriguesSteps: { args: [['axis', 'vec3'], ['angle', 'num'], ['v', 'vec3']], result: 'steps' },
    objectToWorld: { args: [['r', 'quat'], ['t', 'vec3'], ['p', 'vec3']], result: 'vec3' },
    worldToObject: { args: [['r', 'quat'], ['t', 'vec3'], ['p', 'vec3']], result: 'vec3' },
    vectorInfo: { args: [['a', 'vec3'], ['b', 'vec3']], result: 'vectorInfo' },
    skewAxis: { args: [['m', 'mat3']], result: 'skewAxis' },
    quatExp: { args: [['v', 'vec3']], result: 'quat' },
    quatLog: { args: [['q', 'quat']], result: 'vec3' },
    so3Exp: { args: [['r', 'vec3']], result: 'mat3' },
    so3Log: { args: [['m', 'mat3']], result: 'so3Log' },
    angularVelocity: { args: [['q0', 'quat'], ['q1', 'quat'], ['dt', 'num']], result: 'angularVelocity' },
    swingTwist: { args: [['q', 'quat'], ['axis', 'vec3']], result: 'swingTwist' },
    rotvecLerp: { args: [['r0', 'vec3'], ['r1', 'vec3'], ['t', 'num']], result: 'rotvecLerp' },
    rotvecPaths: { args: [['r0', 'vec3'], ['r1', 'vec3'], ['options', { samples: ['num', 129] }]], result: 'rotvecPaths' },
    eulerSequences: { args: [], result: 'list:sequenceInfo' },
  },
};
