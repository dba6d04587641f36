'use strict';
const { angleAtPoint, DIAL_SIZE } = require('../../blocks/angle-field');

const centre = DIAL_SIZE / 2;

describe('the angle dial', () => {
  test('angles run clockwise from straight ahead for right turns, anticlockwise for left turns', () => {
    expect(angleAtPoint(centre, 0, false)).toBe(0);
    expect(angleAtPoint(DIAL_SIZE, centre, false)).toBe(90);
    expect(angleAtPoint(centre, DIAL_SIZE, false)).toBe(180);
    expect(angleAtPoint(0, centre, false)).toBe(270);
    expect(angleAtPoint(0, centre, true)).toBe(90);
    expect(angleAtPoint(DIAL_SIZE, centre, true)).toBe(270);
  });

  test('values snap to 5 degrees, and just short of a full turn is 360', () => {
    const at = (degrees) => {
      const r = (degrees * Math.PI) / 180;
      return [centre + 40 * Math.sin(r), centre - 40 * Math.cos(r)];
    };
    expect(angleAtPoint(...at(31.4), false)).toBe(30);
    expect(angleAtPoint(...at(33), false)).toBe(35);
    expect(angleAtPoint(...at(358.5), false)).toBe(360);
    expect(angleAtPoint(...at(1), false)).toBe(0);
  });
});
