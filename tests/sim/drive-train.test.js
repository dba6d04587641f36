'use strict';
// Whole wheel degrees: the one model of moves and turns the simulator, the tethered robot and the
// emulator's twin share (sim/drive-train.js).
const { createDriveTrain } = require('../../sim/drive-train');
const { makeProfile } = require('../../sim/profile');
const { createWorld } = require('../../sim/world');
const { getArena } = require('../../sim/arenas');

const train = createDriveTrain(makeProfile());

describe('the default drive train (40 mm wheels, 155 mm track)', () => {
  test('a 5 cm step is 143 wheel degrees (143.24 rounded), the same each time and exactly reversed', () => {
    expect(train.straightWheelDeg(5)).toBe(143);
    expect(train.straightWheelDeg(-5)).toBe(-143);
    expect(train.straightCm(5)).toBeCloseTo(143 * Math.PI * 4 / 360, 12);
    expect(train.straightCm(-5)).toBe(-train.straightCm(5));
  });

  test('turns round the cumulative turn: 90° is 349 spin degrees (348.75), a full turn exactly 1395', () => {
    expect(train.spinPerFullTurn).toBe(1395);
    expect(train.fullTurnWhole).toBe(1395);
    expect(train.spinWheelDeg(90000)).toBe(349);
    expect(train.spinWheelDeg(180000)).toBe(698); // 697.5 rounds up
    expect(train.spinWheelDeg(270000)).toBe(1046);
    expect(train.spinWheelDeg(-90000)).toBe(-349);
    expect(train.reduceSpin(1395)).toBe(0);
    expect(train.reduceSpin(-349)).toBe(1046); // a right turn is three left ones, exactly
    expect(train.turnDegOfSpin(349)).toBeCloseTo(90.0645, 4);
    expect(train.turnDegOfSpin(-349)).toBe(train.turnDegOfSpin(1046));
  });

  test('bad geometry is refused with the field names', () => {
    expect(() => createDriveTrain(makeProfile({ wheelDiameterMm: 0 }))).toThrow(/wheelDiameterMm and trackWidthMm must be positive/);
  });
});

describe('the simulated robot moves by those whole degrees', () => {
  const world = () => {
    const w = createWorld(getArena('colour'));
    w.pose = { x: 100, y: 100, heading: 90 };
    return w;
  };

  test('a left turn faces 90.0645° off the start; four right turns come back exactly', () => {
    const w = world();
    const start = w.poseKey();
    w.rotate(90);
    expect(w.pose.heading).toBeCloseTo(90 + 90.0645, 4);
    expect(w.poseKey()[2]).toBe(180000); // the intended heading is what the state key holds
    w.rotate(-90);
    for (let i = 0; i < 4; i += 1) w.rotate(-90);
    expect(w.poseKey()).toEqual(start);
    expect(w.pose.heading).toBe(90);
  });

  test("the twin's motion API: spins and straight wheel degrees land where rotate and drive land", () => {
    const sim = world();
    const twin = world();
    sim.rotate(90);
    sim.drive(5);
    sim.rotate(-45);
    sim.drive(-5);
    twin.spinWheels(349);
    twin.driveWheels(143);
    const saved = twin.saveMotion();
    twin.spinWheels(-100); // a move abandoned mid-way: back to its start
    twin.restoreMotion(saved);
    twin.spinWheels(train.spinWheelDeg(45000) - 349);
    twin.driveWheels(-143);
    expect([twin.pose.x, twin.pose.y, twin.pose.heading]).toEqual([sim.pose.x, sim.pose.y, sim.pose.heading]);
  });
});

describe('a calibrated profile whose full turn is not whole wheel degrees', () => {
  test('spins are not reduced; the heading error stays within half a spin degree', () => {
    const calibrated = createDriveTrain(makeProfile({ wheelDiameterMm: 43.2, trackWidthMm: 112 }));
    expect(calibrated.fullTurnWhole).toBe(0);
    expect(calibrated.reduceSpin(2000)).toBe(2000);
    const halfSpinDeg = 0.5 * (43.2 / 112);
    for (let turns = 1; turns <= 12; turns += 1) {
      const deg = calibrated.turnDegOfSpin(calibrated.spinWheelDeg(turns * 90000));
      expect(Math.abs(deg - turns * 90)).toBeLessThanOrEqual(halfSpinDeg + 1e-9);
    }
  });
});
