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
  /**
   * `samples` evenly spaced t in [0, 1] (default 121, an integer from 2 to 100000); `seq` the Euler
   * sequence of euler-lerp (default 'XYZ'); `longerArc` (default false) sends the quaternion methods and
   * the rotation-vector offset the long way round; `point` (default [1, 0, 0]) is turned by each sample. `options` must be an object (or left out); anything else throws
   * "interpolationCurve: options must be an object, got ...".
   */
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

  // The lecture widgets' functions. Vectors [x, y, z], quaternions {w, x, y, z},
  // matrices row-major, angles in radians; bad input throws like the contract's
  // functions ("fn: argument problem"); results are never NaN, +-Infinity or -0.

  /** Any finite a, b (zero allowed, with the warning ZERO_VECTOR). */
  vectorInfo(a: Vec3, b: Vec3): VectorInfo;
  /** The axis and angle read off R - R^T and the trace; m any finite matrix (NOT_ROTATION warns, no error). */
  skewAxis(m: Mat3): SkewAxis;
  /** exp of the pure quaternion (0, v): (cos|v|, sin|v| v/|v|); exactly {w: 1, x: 0, y: 0, z: 0} at v = 0. */
  quatExp(v: Vec3): Quat;
  /**
   * The vector part of log(q/|q|): atan2(|u|, w) u/|u| with u = (x, y, z), length in [0, pi] (half the
   * rotation angle). Of q as given, not of its w >= 0 representative: log(-q) = (pi - t)(-u/|u|) when
   * log(q) = t u/|u|, a half turn of the half angle away (both double to rotation vectors of the same
   * rotation). log(1) = [0, 0, 0]; log(-1) = [pi, 0, 0] (any pi-long vector would do). Zero q throws.
   */
  quatLog(q: Quat): Vec3;
  /** exp: so(3) -> SO(3), Rodrigues; the same as matrixFromRotvec. */
  so3Exp(r: Vec3): Mat3;
  /** log of a rotation matrix (m must be one): rotvec of length in [0, pi] and hat = [rotvec]x. */
  so3Log(m: Mat3): So3Log;
  /** The constant angular velocity turning q0 into q1 in time dt (finite, > 0), along the shorter arc. */
  angularVelocity(q0: Quat, q1: Quat, dt: number): AngularVelocity;
  /** q/|q| = swing twist, twist about axis (non-zero), swing about an axis perpendicular to it. */
  swingTwist(q: Quat, axis: Vec3): SwingTwist;
  /** The lecture's two ways of interpolating rotation vectors, at t. */
  rotvecLerp(r0: Vec3, r1: Vec3, t: number): RotvecLerp;
  /**
   * Both ways over the whole path, sampled at `samples` evenly spaced t in [0, 1] (default 129, an
   * integer from 2 to 100000): the angle each turns, its least and greatest angular speed (angle per
   * unit t) and where it takes `probe`, a unit vector perpendicular to the axis of R1 R0^T.
   */
  rotvecPaths(r0: Vec3, r1: Vec3, options?: { samples?: number }): RotvecPaths;
  /**
   * The 24 sequences (intrinsic XYZ ... ZYZ, then extrinsic xyz ... zyz) with their kinds, the two
   * singular values of the second angle (lockAngle: pi/2 or 0; otherLock: -pi/2 or pi) and its range.
   */
  eulerSequences(): SequenceInfo[];
}

export interface RotvecPath {
  turned: number;
  speedMin: number;
  speedMax: number;
  points: Vec3[];
}
export interface RotvecPaths {
  probe: Vec3;
  componentWise: RotvecPath;
  offset: RotvecPath;
}
export interface SequenceInfo {
  seq: Seq;
  intrinsic: boolean;
  properEuler: boolean;
  lockAngle: number;
  otherLock: number;
  secondMin: number;
  secondMax: number;
}

/** Warnings of the lecture widgets' functions, beside the contract's codes. */
export type LectureWarningCode =
  | 'ZERO_VECTOR'
  | 'PARALLEL'
  | 'OPPOSITE'
  | 'NOT_ROTATION'
  | 'AXIS_UNDEFINED'
  | 'NEAR_HALF_TURN'
  | 'ANGLE_PI'
  | 'TWIST_UNDEFINED'
  | 'TWIST_NEAR_UNDEFINED';
export interface LectureWarning {
  code: LectureWarningCode;
  /** For a student: what happened and why (English). */
  message: string;
}
export interface VectorInfo {
  dot: number;
  /** a x b, each component from an fma-accurate difference of products. */
  cross: Vec3;
  normA: number;
  normB: number;
  /** atan2(|a x b|, a.b) in [0, pi]; 0 when a or b is zero. */
  angle: number;
  /** The part of a along b, (a.b / b.b) b; [0, 0, 0] when b is zero. */
  projection: Vec3;
  /** a - projection, computed as b x (a x b) / b.b so that it keeps its digits when a and b are nearly parallel. */
  rejection: Vec3;
  /** ZERO_VECTOR (a or b is zero); PARALLEL or OPPOSITE (a x b exactly zero, as rotationBetween tells them). */
  warnings: LectureWarning[];
}
export interface SkewAxis {
  /** (R - R^T) / 2 */
  skew: Mat3;
  /** (R21 - R12, R02 - R20, R10 - R01) / 2 (row, column from 0): sin(angle) times the axis for a rotation. */
  vector: Vec3;
  /** |vector| */
  sinAngle: number;
  /** (trace - 1) / 2 */
  cosAngle: number;
  /** atan2(sinAngle, cosAngle), in [0, pi]. */
  angle: number;
  /** vector / |vector|; null when vector is 0 (at 0 and at 180 degrees R - R^T vanishes). */
  axis: Vec3 | null;
  /** NOT_ROTATION, AXIS_UNDEFINED (axis null), NEAR_HALF_TURN (within 1e-7 rad of 180 degrees). */
  warnings: LectureWarning[];
}
export interface So3Log {
  /** Length in [0, pi]: the same as rotvecFromMatrix. */
  rotvec: Vec3;
  /** [rotvec]x = [[0, -z, y], [z, 0, -x], [-y, x, 0]]. */
  hat: Mat3;
  /** ANGLE_PI within 1e-7 rad of a half turn, where log is two-valued (r and -r). */
  warnings: LectureWarning[];
}
export interface AngularVelocity {
  /** In fixed axes: q1 = exp(world dt / 2) q0, world = 2 log(q1 q0*) / dt. */
  world: Vec3;
  /** In the object's axes: q1 = q0 exp(body dt / 2), body = 2 log(q0* q1) / dt = R0^T world. */
  body: Vec3;
  /** The angle of the relative rotation, in [0, pi]. */
  angle: number;
  /** ANGLE_PI within 1e-7 rad of a half turn apart, where the direction of turning is ambiguous. */
  warnings: LectureWarning[];
}
export interface SwingTwist {
  /** q/|q| twist*: about an axis perpendicular to axis; w has the sign of q's w. */
  swing: Quat;
  /** About axis, with w >= 0: (w, (v.d) d) / |(w, v.d)| of q/|q| = (w, v), d = axis/|axis|. */
  twist: Quat;
  /** Signed angle of twist about axis, in (-pi, pi]. */
  twistAngle: number;
  /** Angle of swing, in [0, pi]. */
  swingAngle: number;
  /**
   * TWIST_UNDEFINED: the swing is a half turn (w and v.d both 0), every twist fits; twist is then the
   * identity and swing = q/|q|. TWIST_NEAR_UNDEFINED within 1e-7 rad of that.
   */
  warnings: LectureWarning[];
}
export interface RotvecLerp {
  /** (1 - t) r0 + t r1 */
  componentWise: Vec3;
  /** The rotation vector of exp(t log(R1 R0^T)) R0, shorter arc; length in [0, pi]. */
  offset: Vec3;
  /** The angle between the two rotations, in [0, pi]. */
  apart: number;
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
