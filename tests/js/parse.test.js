'use strict';
// Contract v1, "Text input": parseNumber, parseVector, parseMatrix and
// parseAngle, with every example the contract gives, literally.

const { loadRotLab } = require('../..');
const h = require('./helpers');

const { PI } = h;
const EXACT = 1e-15;

let rl;
beforeAll(async () => {
  rl = await loadRotLab();
});

// The thrown value, or fails the test when nothing is thrown.
function thrown(fn) {
  try {
    fn();
  } catch (e) {
    return e;
  }
  throw new Error('expected an Error, nothing was thrown');
}

describe('parseNumber: numbers and expressions', () => {
  test.each([
    ['0', 0],
    ['42', 42],
    ['2.5', 2.5],
    ['1e-3', 0.001],
    ['2.5e2', 250],
    ['1 + 2', 3],
    ['7 - 10', -3],
    ['1 - 1', 0],
    ['1-1', 0],
    ['2 * 3', 6],
    ['7/2', 3.5],
    ['2 + 3 * 4', 14],
    ['(2 + 3) * 4', 20],
    ['2^10', 1024],
    ['2^3^2', 512],
    ['-2^2', -4],
    ['(-2)^2', 4],
    ['-(3)', -3],
    ['pi', PI],
    ['π', PI],
    ['e', Math.E],
    ['2*pi', 2 * PI],
    ['sqrt(2)', Math.SQRT2],
    ['sqrt(16)', 4],
    ['sin(pi/6)', Math.sin(PI / 6)],
    ['cos(pi)', -1],
    ['tan(pi/4)', Math.tan(PI / 4)],
    ['asin(1)', PI / 2],
    ['acos(-1)', PI],
    ['atan(1)', PI / 4],
    ['atan2(1, -1)', (3 * PI) / 4],
    ['atan2(-1, 1)', -PI / 4],
    ['abs(-2.5)', 2.5],
    ['sqrt(3)/2', Math.sqrt(3) / 2],
  ])('%p is %p', (text, want) => {
    expect(rl.parseNumber(text)).toBeNear(want, EXACT * Math.max(1, Math.abs(want)));
  });

  test('^ is right-associative and binds tighter than unary minus: -2^2 is -4', () => {
    expect(rl.parseNumber('-2^2')).toBe(-4);
    expect(rl.parseNumber('2^3^2')).toBe(512);
  });
});

describe('parseNumber: units', () => {
  test.each([
    ['90deg', PI / 2],
    ['90°', PI / 2],
    ['90 deg', PI / 2],
    ['90 °', PI / 2],
    ['180deg', PI],
    ['-45deg', -PI / 4],
    ['(45+45)deg', PI / 2],
    ['(45 + 45) deg', PI / 2],
    ['1+90deg', 1 + PI / 2],
    ['45+45deg', 45 + PI / 4],
    ['2*90deg', PI],
    ['pi/2 rad', PI / 2],
    ['1rad', 1],
    ['(1+1) rad', 2],
  ])('%p is %p radians', (text, want) => {
    expect(rl.parseNumber(text)).toBeNear(want, EXACT * Math.max(1, Math.abs(want)));
  });

  test('(45+45)deg is pi/2: the suffix applies to the parenthesised expression just before it', () => {
    expect(rl.parseNumber('(45+45)deg')).toBeNear(PI / 2, EXACT);
  });
});

describe('parseNumber: errors', () => {
  test.each(['1e400', '1/0', '-1e400', '2^2000', '1/(1-1)', '1e308*10', '0/0', 'sqrt(-1)', 'asin(2)', 'acos(-1.5)'])(
    '%p is not finite: an Error',
    (text) => {
      const e = thrown(() => rl.parseNumber(text));
      expect(e).toBeInstanceOf(Error);
      expect(e.message).not.toMatch(/NaN|Infinity/);
      expect(rl.parseNumber('1+1')).toBe(2);
    },
  );

  test.each([
    ['1 + * 2', 5],
    ['2 $ 3', 3],
    ['1 2', 3],
    ['sin(', 5],
    ['π + * 2', 5],
  ])('syntax error in %p: says what was expected, at column %p (from 1)', (text, col) => {
    const e = thrown(() => rl.parseNumber(text));
    expect(e).toBeInstanceOf(Error);
    expect(e.message).toMatch(/expected/i);
    expect(e.message).toMatch(new RegExp(`column ${col}\\b`));
  });

  test("an unclosed '(' says a ')' was expected, and where", () => {
    const e = thrown(() => rl.parseNumber('(1+2'));
    expect(e.message).toMatch(/expected/i);
    expect(e.message).toMatch(/\)/);
    expect(e.message).toMatch(/column \d+/);
  });

  test.each(['', '   ', '+', '()', 'foo', 'sqrt 2 2', '1..2'])('%p is an Error', (text) => {
    expect(() => rl.parseNumber(text)).toThrow(Error);
  });
});

describe('parseVector', () => {
  test.each([
    ['1 2 3', [1, 2, 3]],
    ['1, 2, 3', [1, 2, 3]],
    ['1,2,3', [1, 2, 3]],
    ['0 -1 0', [0, -1, 0]],
    ['1 -1 2', [1, -1, 2]],
    ['1 - 1 2 3', [0, 2, 3]],
    ['1-1 2 3', [0, 2, 3]],
    ['1 - 1, 2, 3', [0, 2, 3]],
    ['pi/2 0 -pi', [PI / 2, 0, -PI]],
    ['90deg 0 -45deg', [PI / 2, 0, -PI / 4]],
    ['sqrt(2)/2 -sqrt(2)/2 0', [Math.SQRT1_2, -Math.SQRT1_2, 0]],
    ['atan2(1, 1) 0 0', [PI / 4, 0, 0]],
    ['1 2 3\r\n', [1, 2, 3]],
    ['  1 2 3  ', [1, 2, 3]],
  ])('%p is %j', (text, want) => {
    expect(rl.parseVector(text)).toBeNear(want, EXACT);
  });

  test("'0 -1 0' is three entries while '1 - 1' and '1-1' are one", () => {
    expect(rl.parseVector('0 -1 0')).toEqual([0, -1, 0]);
    expect(() => rl.parseVector('1 - 1')).toThrow(Error);
    expect(() => rl.parseVector('1-1')).toThrow(Error);
  });

  test.each(['1 2', '1 2 3 4', '', '1, 2,', '1 2 1e400', '1 2 1/0', '1 2 *'])('%p is an Error', (text) => {
    const e = thrown(() => rl.parseVector(text));
    expect(e).toBeInstanceOf(Error);
    expect(e.message).not.toMatch(/NaN|Infinity/);
    expect(rl.parseVector('1 2 3')).toEqual([1, 2, 3]);
  });

  test('a syntax error gives its column', () => {
    const e = thrown(() => rl.parseVector('1 2 $'));
    expect(e.message).toMatch(/expected/i);
    expect(e.message).toMatch(/column 5\b/);
  });
});

describe('parseMatrix', () => {
  const M = [
    [1, 2, 3],
    [4, 5, 6],
    [7, 8, 10],
  ];

  test.each([
    ['1 2 3; 4 5 6; 7 8 10'],
    ['1 2 3\n4 5 6\n7 8 10'],
    ['1 2 3\r\n4 5 6\r\n7 8 10'],
    ['1 2 3\r\n4 5 6\r\n7 8 10\r\n\r\n'],
    ['1 2 3\n4 5 6\n7 8 10\n\n\n'],
    ['[[1,2,3],[4,5,6],[7,8,10]]'],
    ['[[1, 2, 3], [4, 5, 6], [7, 8, 10]]'],
    ['[[1 2 3],[4 5 6],[7 8 10]]'],
    ['[[1 2 3] [4 5 6] [7 8 10]]'],
    ['1, 2, 3; 4, 5, 6; 7, 8, 10'],
  ])('%p is row-major [[1, 2, 3], [4, 5, 6], [7, 8, 10]]', (text) => {
    expect(rl.parseMatrix(text)).toEqual(M);
  });

  test("the contract's identity examples", () => {
    expect(rl.parseMatrix('1 0 0; 0 1 0; 0 0 1')).toEqual(h.I3());
    expect(rl.parseMatrix('[[1,0,0],[0,1,0],[0,0,1]]')).toEqual(h.I3());
  });

  test('entries are expressions; -sin after a space starts a new entry', () => {
    const m = rl.parseMatrix('cos(pi/3) -sin(pi/3) 0; sin(pi/3) cos(pi/3) 0; 0 0 1');
    expect(m).toBeNear(h.Rz(PI / 3), EXACT);
    const d = rl.parseMatrix('cos(60deg) -sin(60deg) 0\nsin(60deg) cos(60deg) 0\n0 0 1');
    expect(d).toBeNear(h.Rz(PI / 3), EXACT);
  });

  test("'0 -1 0; 1 0 0; 0 0 1' is the quarter turn about z and is usable as a rotation", () => {
    const m = rl.parseMatrix('0 -1 0; 1 0 0; 0 0 1');
    expect(m).toEqual([
      [0, -1, 0],
      [1, 0, 0],
      [0, 0, 1],
    ]);
    expect(rl.axisAngleFromMatrix(m).axis).toBeNear([0, 0, 1], EXACT);
  });

  test("'1 - 1' in a row is one entry", () => {
    expect(rl.parseMatrix('1 - 1 0 0; 0 1 0; 0 0 1')).toEqual([
      [0, 0, 0],
      [0, 1, 0],
      [0, 0, 1],
    ]);
  });

  test.each([
    ['1 0 0; 0 1 0'],
    ['1 0 0; 0 1 0; 0 0 1; 0 0 0'],
    ['1 0; 0 1 0; 0 0 1'],
    ['1 0 0 0; 0 1 0; 0 0 1'],
    ['1e400 0 0; 0 1 0; 0 0 1'],
    ['1/0 0 0; 0 1 0; 0 0 1'],
    ['[[1,0,0],[0,1,0]]'],
    ['[[1,0,0],[0,1,0],[0,0,1]'],
    [''],
  ])('%p is an Error', (text) => {
    const e = thrown(() => rl.parseMatrix(text));
    expect(e).toBeInstanceOf(Error);
    expect(e.message).not.toMatch(/NaN|Infinity/);
    expect(rl.parseMatrix('1 0 0; 0 1 0; 0 0 1')).toEqual(h.I3());
  });

  test('a syntax error on a later line gives the column on that line', () => {
    const e = thrown(() => rl.parseMatrix('1 2 3\n4 5 $\n7 8 9'));
    expect(e.message).toMatch(/expected/i);
    expect(e.message).toMatch(/column 5\b/);
    const crlf = thrown(() => rl.parseMatrix('1 2 3\r\n4 5 $\r\n7 8 9'));
    expect(crlf.message).toMatch(/column 5\b/);
  });

  test('a syntax error on a single line gives its column', () => {
    const e = thrown(() => rl.parseMatrix('1 0 0; 0 1 0; 0 0 $'));
    expect(e.message).toMatch(/expected/i);
    expect(e.message).toMatch(/column 19\b/);
  });
});

describe('parseAngle', () => {
  test("with 'deg', '90' and 'pi/2 rad' are both pi/2", () => {
    expect(rl.parseAngle('90', 'deg')).toBeNear(PI / 2, EXACT);
    expect(rl.parseAngle('pi/2 rad', 'deg')).toBeNear(PI / 2, EXACT);
  });

  test.each([
    ['90', 'deg', PI / 2],
    ['-30', 'deg', -PI / 6],
    ['45+45', 'deg', PI / 2],
    ['90deg', 'deg', PI / 2],
    ['90°', 'deg', PI / 2],
    ['1 rad', 'deg', 1],
    ['pi/2', 'rad', PI / 2],
    ['90', 'rad', 90],
    ['1.5', 'rad', 1.5],
    ['90deg', 'rad', PI / 2],
    ['90 deg', 'rad', PI / 2],
    ['90°', 'rad', PI / 2],
    ['(45+45)deg', 'rad', PI / 2],
    ['pi/2 rad', 'rad', PI / 2],
  ])('(%p, %p) is %p', (text, unit, want) => {
    expect(rl.parseAngle(text, unit)).toBeNear(want, EXACT * Math.max(1, Math.abs(want)));
  });

  test.each([
    ['', 'deg'],
    ['1/0', 'deg'],
    ['1e400', 'rad'],
    ['90 *', 'deg'],
  ])('(%p, %p) is an Error', (text, unit) => {
    const e = thrown(() => rl.parseAngle(text, unit));
    expect(e).toBeInstanceOf(Error);
    expect(e.message).not.toMatch(/NaN|Infinity/);
  });

  test.each(['degrees', 'radians', 'grad', '', 'turn'])('unit %p is an Error that names unit', (unit) => {
    const e = thrown(() => rl.parseAngle('90', unit));
    expect(e).toBeInstanceOf(Error);
    expect(e.message).toMatch(/\bunit\b/);
    expect(rl.parseAngle('90', 'deg')).toBeNear(PI / 2, EXACT);
  });
});

describe('parseAngle: a sum of suffixed and plain terms reads the plain ones in the unit', () => {
  let rl2;
  beforeAll(async () => {
    rl2 = await require('../..').loadRotLab();
  });
  test.each([
    ['45 + 45deg', 'deg', Math.PI / 2],
    ['1rad + 90', 'deg', 1 + Math.PI / 2],
    ['90deg + 0.5', 'deg', Math.PI / 2 + (0.5 / 180) * Math.PI],
    ['45 + 45deg', 'rad', 45 + Math.PI / 4],
  ])('parseAngle(%p, %p)', (text, unit, expected) => {
    expect(rl2.parseAngle(text, unit)).toBeCloseTo(expected, 14);
  });
});
