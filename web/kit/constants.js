// Names every widget shares. The sequences are the core's: a test checks
// SEQUENCES against rl.playground.eulerSequences() (tests/js/web/kit.test.js).

// The 12 intrinsic Euler sequences (upper case), in the order the page lists
// them: the six Tait–Bryan sequences, then the six proper Euler ones. Lower
// case is the same sequence extrinsic.
export const SEQUENCES = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];

export const XYZ = ['x', 'y', 'z'];
export const WXYZ = ['w', 'x', 'y', 'z'];

// The components of a quaternion in the host's order: 'wxyz' (Hamilton,
// scalar first, the core's) or 'xyzw' (scalar last: scipy, three.js).
export const quatComps = (order) => (order === 'xyzw' ? ['x', 'y', 'z', 'w'] : WXYZ);
