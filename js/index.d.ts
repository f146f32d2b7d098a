// RotLab JavaScript API, contract v1.2 (see ../shared/api.md in the project).
// The functions, their results and the message codes are generated from the
// wire's one description (wire/schema.cjs, wire/codes) into wire.gen.d.ts.
// Angles are radians. Mat3 is row-major: m[i][j] is row i, column j.

export type Vec3 = [number, number, number];
export type Mat3 = [Vec3, Vec3, Vec3];
/** q = w + xi + yj + zk, Hamilton product; rotates p by q p q*. */
export interface Quat {
  w: number;
  x: number;
  y: number;
  z: number;
}
type Axes = 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX' | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';
/** Upper case: intrinsic (axes move with the object); lower case: extrinsic (fixed world axes). */
export type Seq = Axes | Lowercase<Axes>;
export type Method = 'matrix-lerp' | 'euler-lerp' | 'rotvec-lerp' | 'rotvec-offset' | 'quat-lerp' | 'nlerp' | 'slerp';
export type AngleUnit = 'deg' | 'rad';

import type {
  WireFunctions,
  WirePlayground,
  WireEuler,
  WireAxisAngle,
  WireCheck,
  WireInterpolated,
  WireAnalysis,
  WireCurveSample,
  WireVectorInfo,
  WireSkewAxis,
  WireSo3Log,
  WireAngularVelocity,
  WireSwingTwist,
  WireRotvecLerp,
  Message,
  MessageCode,
  MessageParams,
} from './wire.gen';

export * from './wire.gen';
export type EulerResult = WireEuler;
export type AxisAngle = WireAxisAngle;
export type MatrixCheck = WireCheck;
export type Interpolated = WireInterpolated;
export type Analysis = WireAnalysis;
export type CurveSample = WireCurveSample;
export type VectorInfo = WireVectorInfo;
export type SkewAxis = WireSkewAxis;
export type So3Log = WireSo3Log;
export type AngularVelocity = WireAngularVelocity;
export type SwingTwist = WireSwingTwist;
export type RotvecLerp = WireRotvecLerp;
/** A warning of analyze or of rl.playground: code, params, English sentence. */
export type Warning = Message;

export type AnalysisInput =
  | { matrix: Mat3 }
  | { quat: Quat }
  | { euler: { seq: Seq; angles: Vec3 } }
  | { axisAngle: { axis: Vec3; angle: number } }
  | { rotvec: Vec3 };

/**
 * Every Error rl throws (contract v1.2): `code` names the problem, `params` holds what the
 * sentence is made of (at least function and argument; for text, line and column); `message`
 * is the English sentence. The codes and their params: MessageParams (wire/codes/*.cjs).
 */
export interface RotLabError<C extends MessageCode = MessageCode> extends Error {
  code: C;
  params: MessageParams[C];
}

/** A zero-copy buffer of doubles in the module's memory (contract v1.1). */
export interface BatchBuffer {
  readonly length: number;
  /** A view of the buffer; read it again after any call, it is replaced when memory grows. */
  readonly array: Float64Array;
  /** Using the buffer afterwards throws. */
  free(): void;
}
export type BatchArray = Float64Array | BatchBuffer;

/**
 * Flat arrays of n items: quaternions w,x,y,z (4 numbers), matrices row-major (9),
 * Euler angles and vectors (3). `out`, when given, is written into and returned.
 * Bad input throws an Error naming the index of the first bad item.
 */
export interface RotLabBatch {
  alloc(length: number): BatchBuffer;
  quatFromEuler<O extends BatchArray = Float64Array>(seq: Seq, angles: BatchArray, out?: O): O;
  eulerFromQuat<O extends BatchArray = Float64Array>(quats: BatchArray, seq: Seq, out?: O): O;
  matrixFromQuat<O extends BatchArray = Float64Array>(quats: BatchArray, out?: O): O;
  quatFromMatrix<O extends BatchArray = Float64Array>(matrices: BatchArray, out?: O): O;
  slerp<O extends BatchArray = Float64Array>(q0s: BatchArray, q1s: BatchArray, t: number | BatchArray, out?: O): O;
  rotateVectors<O extends BatchArray = Float64Array>(quats: BatchArray, vectors: BatchArray, out?: O): O;
}

/** What the playground's widgets need beyond the contract. */
export interface RotLabPlayground extends WirePlayground {}

/** Every function validates its arguments and throws a RotLabError naming the argument and the problem. */
export interface RotLab extends WireFunctions {
  batch: RotLabBatch;
  playground: RotLabPlayground;
}

/** Loads the wasm module once; later calls resolve to the same API object. */
export function loadRotLab(): Promise<RotLab>;
export default loadRotLab;
