// The converter's state in the URL fragment, readable by a person:
//   #euler=ZYX:72,45,60&deg          (upper case intrinsic, lower case extrinsic)
//   #quat=1,0,0,0  #rotvec=0,0,90&deg  #axis=0,0,1&angle=90&deg
//   #matrix=1,0,0;0,1,0;0,0,1  (kept as typed, even when it is not a rotation)
//   &rad  &order=xyzw
// A fragment is data, never markup: every value goes through the core's
// parsers, and what cannot be read is ignored and named.

const SEQ = /^([XYZ]{3}|[xyz]{3})$/;

// {input, seq, degrees, order, ignored[]} where input is an analyze() input
// (or null: keep the default rotation).
export function readLink(hash, rl) {
  const params = new URLSearchParams(String(hash || '').replace(/^#/, ''));
  const degrees = !params.has('rad');
  const unit = degrees ? 'deg' : 'rad';
  const out = { input: null, seq: null, degrees, order: params.get('order') === 'xyzw' ? 'xyzw' : 'wxyz', ignored: [] };
  const list = (text, parse) => String(text).split(',').map((t) => parse(t));
  const forms = {
    euler: (v) => {
      const [seq, angles] = v.split(':');
      if (!SEQ.test(seq || '')) throw new Error('the sequence must be three axis letters such as ZYX or zyx');
      const a = list(angles || '', (t) => rl.parseAngle(t, unit));
      if (a.length !== 3) throw new Error('three angles are needed');
      out.seq = seq;
      return { euler: { seq, angles: a } };
    },
    quat: (v) => {
      const q = list(v, (t) => rl.parseNumber(t));
      if (q.length !== 4) throw new Error('four numbers w,x,y,z are needed');
      return { quat: out.order === 'xyzw' ? { x: q[0], y: q[1], z: q[2], w: q[3] } : { w: q[0], x: q[1], y: q[2], z: q[3] } };
    },
    matrix: (v) => ({ matrix: rl.parseMatrix(v) }),
    rotvec: (v) => ({ rotvec: list(v, (t) => rl.parseAngle(t, unit)) }),
    axis: (v) => ({ axisAngle: { axis: rl.parseVector(v), angle: rl.parseAngle(params.get('angle') || '', unit) } }),
  };
  for (const [key, value] of params) {
    if (forms[key]) {
      if (out.input) {
        out.ignored.push(`${key} (only one rotation per link)`);
        continue;
      }
      try {
        out.input = forms[key](value);
        rl.analyze(out.input); // a rotation the core accepts
      } catch (e) {
        out.input = null;
        out.ignored.push(`${key}: ${String(e.message).replace(/^[a-zA-Z]+: /, '')}`);
      }
    } else if (!['deg', 'rad', 'order', 'angle'].includes(key)) {
      out.ignored.push(`${key} (not a setting RotLab knows)`);
    }
  }
  return out;
}

const num = (x) => String(Number(x.toPrecision(12)));

// The fragment for the converter's current state.
export function writeLink({ seq, angles, matrix, degrees, order }) {
  const parts = [];
  if (matrix) parts.push(`matrix=${matrix.map((r) => r.map(num).join(',')).join(';')}`);
  else parts.push(`euler=${seq}:${angles.map((a) => num(degrees ? (a * 180) / Math.PI : a)).join(',')}`);
  parts.push(degrees ? 'deg' : 'rad');
  if (order === 'xyzw') parts.push('order=xyzw');
  return `#${parts.join('&')}`;
}

// One rotation as the value of a widget's setting (a link key or an element
// attribute such as from="…"), in the same notations as the converter's keys:
//   ZYX:72,45,60          Euler angles (upper case intrinsic, lower extrinsic)
//   quat:1,0,0,0          a quaternion, w,x,y,z (x,y,z,w with order xyzw)
//   rotvec:0,0,90         a rotation vector
//   axis:0,0,1:90         an axis and an angle
//   matrix:1,0,0;0,1,0;0,0,1
// Angles in degrees unless `degrees` is false. Returns an analyze() input;
// throws the core's message (or ours) when the text is not a rotation.
export function readRotation(text, rl, { degrees = true, order = 'wxyz' } = {}) {
  const s = String(text).trim();
  const unit = degrees ? 'deg' : 'rad';
  const colon = s.indexOf(':');
  if (colon < 0) throw new Error('write a rotation as ZYX:a,b,c or quat:w,x,y,z (or rotvec:, axis:, matrix:)');
  const head = s.slice(0, colon);
  const rest = s.slice(colon + 1);
  const list = (t, parse) => t.split(',').map((x) => parse(x));
  let input;
  if (SEQ.test(head)) {
    const angles = list(rest, (t) => rl.parseAngle(t, unit));
    if (angles.length !== 3) throw new Error('three angles are needed');
    input = { euler: { seq: head, angles } };
  } else if (head === 'quat') {
    const q = list(rest, (t) => rl.parseNumber(t));
    if (q.length !== 4) throw new Error('four numbers are needed');
    input = { quat: order === 'xyzw' ? { x: q[0], y: q[1], z: q[2], w: q[3] } : { w: q[0], x: q[1], y: q[2], z: q[3] } };
  } else if (head === 'rotvec') {
    input = { rotvec: list(rest, (t) => rl.parseAngle(t, unit)) };
    if (input.rotvec.length !== 3) throw new Error('three components are needed');
  } else if (head === 'axis') {
    const [axis, angle] = rest.split(':');
    input = { axisAngle: { axis: rl.parseVector(axis || ''), angle: rl.parseAngle(angle || '', unit) } };
  } else if (head === 'matrix') {
    input = { matrix: rl.parseMatrix(rest) };
  } else {
    throw new Error(`"${head.slice(0, 20)}" is not a rotation form: use a sequence such as ZYX, or quat, rotvec, axis, matrix`);
  }
  rl.analyze(input); // throws the core's message for a non-rotation
  return input;
}

// The setting's text for a rotation: its Euler angles in `seq` (readable),
// or the quaternion when asked for, in the host's `order` (w,x,y,z, or
// x,y,z,w with 'xyzw'): readRotation with the same order and degrees reads
// it back.
export function writeRotation(analysis, { degrees = true, seq = null, form = 'euler', order = 'wxyz' } = {}) {
  if (form === 'quat') {
    const q = analysis.quat;
    const parts = order === 'xyzw' ? [q.x, q.y, q.z, q.w] : [q.w, q.x, q.y, q.z];
    return `quat:${parts.map(num).join(',')}`;
  }
  const e = analysis.euler;
  if (seq && e.seq !== seq) throw new Error('writeRotation: analyze the rotation with the sequence to write');
  return `${e.seq}:${e.angles.map((a) => num(degrees ? (a * 180) / Math.PI : a)).join(',')}`;
}
