// A BVH joint's CHANNELS line and one frame's values for it, read as text.
//
// BVH (Biovision Hierarchy) lists each joint's channels in the order their
// values appear in a frame, e.g. "CHANNELS 6 Xposition Yposition Zposition
// Zrotation Xrotation Yrotation", angles in degrees. The joint's rotation is
// the product of its rotation channels in that order,
//   R = R_first · R_second · R_third      (Zrotation Xrotation Yrotation: Rz · Rx · Ry),
// which is RotLab's (and scipy's) intrinsic sequence of those axes, 'ZXY'.
// This module only reads the text; the core turns the angles into the
// rotation (rl.parseAngle, rl.analyze).
import { registerZh } from './i18n.js';

export const POSITIONS = ['Xposition', 'Yposition', 'Zposition'];
export const ROTATIONS = ['Xrotation', 'Yrotation', 'Zrotation'];
const NAMES = [...POSITIONS, ...ROTATIONS];
const MAX_TEXT = 1000;
// A token in a message: short, and with control and format characters (NUL,
// bidirectional overrides, ...) replaced, so that it reads as what it is.
const shown = (token) => {
  const t = [...token].slice(0, 25).join('').replace(/\p{C}/gu, '\uFFFD');
  return [...token].length > 24 ? `${[...t].slice(0, 24).join('')}…` : t;
};

// An error a widget can translate: `key` is the English template (an i18n
// key), `params` fill it, `field` is 'channels' or 'values'; `cause`, when
// there is one, is the core's error behind params.message (the widget
// translates it with errorText, lib/dom.js).
export class BvhError extends Error {
  constructor(field, key, params = {}, cause = undefined) {
    super(key.replace(/\{(\w+)\}/g, (all, k) => (k in params ? String(params[k]) : all)));
    this.field = field;
    this.key = key;
    this.params = params;
    this.cause = cause;
  }
}

registerZh({
  'Paste a CHANNELS line, such as CHANNELS 3 Zrotation Xrotation Yrotation.':
    '请粘贴一行 CHANNELS，例如 CHANNELS 3 Zrotation Xrotation Yrotation。',
  'The text is too long for one CHANNELS line ({n} characters).': '文本太长，不像一行 CHANNELS（{n} 个字符）。',
  'CHANNELS must be followed by the number of channels, not "{token}".': 'CHANNELS 后面应是通道数，而不是 “{token}”。',
  'CHANNELS {n} announces {n} channels, but {m} names follow.': 'CHANNELS {n} 声明了 {n} 个通道，但后面有 {m} 个名称。',
  'Unknown channel "{name}": a BVH channel is one of Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation.':
    '未知通道 “{name}”：BVH 通道只能是 Xposition、Yposition、Zposition、Xrotation、Yrotation、Zrotation 之一。',
  '{name} appears twice: each axis has one channel per joint.': '{name} 出现了两次：每个关节的每个轴只有一个通道。',
  'There is no rotation channel (Xrotation, Yrotation or Zrotation), so there is no rotation to build.':
    '没有旋转通道（Xrotation、Yrotation 或 Zrotation），因此无法构造旋转。',
  'The text is too long for one joint’s values ({n} characters).': '文本太长，不像一个关节的数值（{n} 个字符）。',
  '{count} channels need {count} values, one per channel, in the same order; found {found}.':
    '{count} 个通道需要 {count} 个数值，每个通道一个，顺序相同；实际有 {found} 个。',
  'Value {i} ({channel}): {message}': '第 {i} 个数值（{channel}）：{message}',
});

// The channel names of a CHANNELS line, spelled as BVH spells them. The
// "CHANNELS n" prefix may be left out; names are read without regard to case.
export function parseChannels(text) {
  const s = String(text ?? '');
  if (s.length > MAX_TEXT) throw new BvhError('channels', 'The text is too long for one CHANNELS line ({n} characters).', { n: s.length });
  let tokens = s.trim().split(/\s+/).filter(Boolean);
  if (tokens.length && tokens[0].toUpperCase() === 'CHANNELS') {
    tokens = tokens.slice(1);
    if (!tokens.length) throw new BvhError('channels', 'Paste a CHANNELS line, such as CHANNELS 3 Zrotation Xrotation Yrotation.');
    if (!/^\d{1,3}$/.test(tokens[0]))
      throw new BvhError('channels', 'CHANNELS must be followed by the number of channels, not "{token}".', { token: shown(tokens[0]) });
  }
  if (tokens.length && /^\d{1,3}$/.test(tokens[0])) {
    const n = Number(tokens[0]);
    tokens = tokens.slice(1);
    if (tokens.length !== n)
      throw new BvhError('channels', 'CHANNELS {n} announces {n} channels, but {m} names follow.', { n, m: tokens.length });
  }
  if (!tokens.length) throw new BvhError('channels', 'Paste a CHANNELS line, such as CHANNELS 3 Zrotation Xrotation Yrotation.');
  const channels = tokens.map((token) => {
    const name = NAMES.find((c) => c.toLowerCase() === token.toLowerCase());
    if (!name) {
      throw new BvhError(
        'channels',
        'Unknown channel "{name}": a BVH channel is one of Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation.',
        {
          name: shown(token),
        },
      );
    }
    return name;
  });
  const seen = new Set();
  for (const c of channels) {
    if (seen.has(c)) throw new BvhError('channels', '{name} appears twice: each axis has one channel per joint.', { name: c });
    seen.add(c);
  }
  if (!channels.some((c) => ROTATIONS.includes(c))) {
    throw new BvhError('channels', 'There is no rotation channel (Xrotation, Yrotation or Zrotation), so there is no rotation to build.');
  }
  return channels;
}

// The RotLab sequence of the rotation channels: their axes in order, upper
// case (intrinsic). With fewer than three rotation channels the missing axes
// follow with angle 0, so that Zrotation Xrotation is 'ZXY' with [z, x, 0].
export function sequenceOf(channels) {
  const axes = channels.filter((c) => ROTATIONS.includes(c)).map((c) => c[0]);
  return [...axes, ...['X', 'Y', 'Z'].filter((a) => !axes.includes(a))].join('');
}

// One frame's values for the joint, white space or commas between them:
// rotations in degrees through the core's angle parser (so `90`, `pi/2 rad`),
// positions as they are. → {seq, angles (radians, the sequence's order),
// degrees (the angle texts as typed), position ({Xposition: v, ...})}.
export function readFrame(rl, channels, text) {
  const s = String(text ?? '');
  if (s.length > MAX_TEXT) throw new BvhError('values', 'The text is too long for one joint’s values ({n} characters).', { n: s.length });
  const tokens = s
    .trim()
    .split(/[\s,]+/)
    .filter(Boolean);
  if (tokens.length !== channels.length) {
    throw new BvhError('values', '{count} channels need {count} values, one per channel, in the same order; found {found}.', {
      count: channels.length,
      found: tokens.length,
    });
  }
  const seq = sequenceOf(channels);
  const angles = [0, 0, 0];
  const degrees = ['0', '0', '0'];
  const position = {};
  channels.forEach((channel, i) => {
    let value;
    try {
      value = ROTATIONS.includes(channel) ? rl.parseAngle(tokens[i], 'deg') : rl.parseNumber(tokens[i]);
    } catch (e) {
      const message = String(e && e.message ? e.message : e).replace(/^[a-zA-Z]+: /, '');
      throw new BvhError('values', 'Value {i} ({channel}): {message}', { i: i + 1, channel, message }, e);
    }
    if (ROTATIONS.includes(channel)) {
      const k = seq.indexOf(channel[0]);
      angles[k] = value;
      degrees[k] = tokens[i];
    } else {
      position[channel] = value;
    }
  });
  return { seq, angles, degrees, position };
}

// The joint's rotation: the text read, and the core's analysis of it (every
// form, Euler angles reported in the joint's own sequence).
export function jointRotation(rl, channelsText, valuesText) {
  const channels = parseChannels(channelsText);
  const frame = readFrame(rl, channels, valuesText);
  const analysis = rl.analyze({ euler: { seq: frame.seq, angles: frame.angles } }, { seq: frame.seq });
  return { channels, ...frame, analysis };
}
