// RotLab JavaScript API, contract v1 (see ../shared/api.md in the project).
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

/** First and third angle in (-pi, pi]; second in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler). */
export interface EulerResult {
  angles: Vec3;
  /** Second angle within 1e-7 rad of its singular value; the third angle is then 0. */
  gimbalLock: boolean;
}
/** angle in [0, pi], axis a unit vector. */
export interface AxisAngle {
  axis: Vec3;
  angle: number;
}
export interface MatrixCheck {
  determinant: number;
  /** ||m^T m - I||_F */
  orthogonalityError: number;
  /** orthogonalityError <= 1e-6 and determinant > 0 */
  isRotation: boolean;
}
export interface Interpolated {
  matrix: Mat3;
  isRotation: boolean;
  /** 'quat-lerp' only: length of the un-normalised quaternion. */
  norm?: number;
}

export type WarningCode =
  | 'GIMBAL_LOCK'
  | 'NEAR_GIMBAL_LOCK'
  | 'AXIS_UNDEFINED'
  | 'AXIS_SIGN_AMBIGUOUS'
  | 'NOT_ORTHOGONAL'
  | 'REFLECTION'
  | 'NOT_UNIT';
export interface Warning {
  code: WarningCode;
  /** For a student: what happened and why. */
  message: string;
}
export type AnalysisInput =
  | { matrix: Mat3 }
  | { quat: Quat }
  | { euler: { seq: Seq; angles: Vec3 } }
  | { axisAngle: AxisAngle }
  | { rotvec: Vec3 };
export interface Analysis {
  matrix: Mat3;
  quat: Quat;
  euler: { seq: Seq; angles: Vec3; gimbalLock: boolean };
  axisAngle: AxisAngle;
  rotvec: Vec3;
  warnings: Warning[];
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

/** What the playground's widgets need beyond contract v1 (not part of the contract). */
export interface CurveSample {
  t: number;
  matrix: Mat3;
  isRotation: boolean;
  norm: number;
  determinant: number;
  orthogonalityError: number;
  angularSpeed: number;
  point: Vec3;
}
export interface RotLabPlayground {
  interpolationCurve(
    method: Method,
    q0: Quat,
    q1: Quat,
    options?: { samples?: number; seq?: Seq; longerArc?: boolean; point?: Vec3 },
  ): CurveSample[];
  rodriguesSteps(
    axis: Vec3,
    angle: number,
    v: Vec3,
  ): { axis: Vec3; parallel: Vec3; perpendicular: Vec3; kCrossV: Vec3; turned: Vec3; result: Vec3 };
  objectToWorld(r: Quat, t: Vec3, p: Vec3): Vec3;
  worldToObject(r: Quat, t: Vec3, p: Vec3): Vec3;
}

/** Every function validates its arguments and throws an Error naming the argument and the problem. */
export interface RotLab {
  matrixFromQuat(q: Quat): Mat3;
  /** m must be a rotation (||m^T m - I||_F <= 1e-6, det > 0); result has w >= 0. */
  quatFromMatrix(m: Mat3): Quat;
  matrixFromEuler(seq: Seq, angles: Vec3): Mat3;
  eulerFromMatrix(m: Mat3, seq: Seq): EulerResult;
  quatFromEuler(seq: Seq, angles: Vec3): Quat;
  eulerFromQuat(q: Quat, seq: Seq): EulerResult;
  matrixFromAxisAngle(axis: Vec3, angle: number): Mat3;
  axisAngleFromMatrix(m: Mat3): AxisAngle;
  quatFromAxisAngle(axis: Vec3, angle: number): Quat;
  axisAngleFromQuat(q: Quat): AxisAngle;
  quatFromRotvec(v: Vec3): Quat;
  /** Length in [0, pi]. */
  rotvecFromQuat(q: Quat): Vec3;
  matrixFromRotvec(v: Vec3): Mat3;
  rotvecFromMatrix(m: Mat3): Vec3;

  rotateVector(q: Quat, v: Vec3): Vec3;
  /** a b: b applied first, then a. Raw quaternions. */
  quatMultiply(a: Quat, b: Quat): Quat;
  quatConjugate(q: Quat): Quat;
  /** q* / |q|^2 for any non-zero q. */
  quatInverse(q: Quat): Quat;
  quatNormalize(q: Quat): Quat;
  /** Minimal rotation taking direction a to direction b; a half turn for opposite directions. */
  rotationBetween(a: Vec3, b: Vec3): Quat;
  rodrigues(axis: Vec3, angle: number, v: Vec3): Vec3;

  /** Any finite 3x3. */
  checkMatrix(m: Mat3): MatrixCheck;
  /** The rotation closest to m in the Frobenius norm (det +1, also when det m <= 0). */
  nearestRotation(m: Mat3): Mat3;

  /** Shorter arc, constant angular speed. */
  slerp(q0: Quat, q1: Quat, t: number): Quat;
  nlerp(q0: Quat, q1: Quat, t: number): Quat;
  interpolate(method: Method, q0: Quat, q1: Quat, t: number, seq?: Seq): Interpolated;

  parseNumber(text: string): number;
  parseVector(text: string): Vec3;
  parseMatrix(text: string): Mat3;
  /** unit is the unit of a plain number; a deg / ° / rad suffix overrides it. Returns radians. */
  parseAngle(text: string, unit: AngleUnit): number;

  analyze(input: AnalysisInput, options?: { seq?: Seq }): Analysis;

  batch: RotLabBatch;
  playground: RotLabPlayground;
}

/** Loads the wasm module once; later calls resolve to the same API object. */
export function loadRotLab(): Promise<RotLab>;
export default loadRotLab;
