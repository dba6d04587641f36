'use strict';
// Two NXTs at once in the robot panel (issue 11): `evobot nxt emulate --bricks 2` serves two bricks
// in ONE arena, each on its own pty; the panel links one as NXT 1 and the other as NXT 2, each under
// its own tab with its own monitors, drive pad and calibration. The bricks see each other, and Play
// on robot starts each robot's own tab's program at once; each outcome is the simulator's for the
// team in that arena, and both robots' ghosts are drawn over the one arena.
const lang = require('../../lang');
const { runRobots } = require('../../sim/arena-robots');
const { describeInBrowser, useAppHost, openApp, stopChild } = require('./support/browser');
const { startEmulatorCli } = require('../nxt/support/emulator-cli');
const { repeatedNames } = require('./support/names');

jest.setTimeout(120000);

const STEPS = 30;
const FIRST = 'ifelse (obstacle-ahead?) [ right 90 ] [ forward ]';
const SECOND = 'stop'; // robot 2 stands where it is: an obstacle in robot 1's way
const STARTS = [{ x: 120, y: 90, heading: 0 }, { x: 170, y: 90, heading: 180 }]; // facing each other, 50 cm apart

/** The simulator's outcome for each robot of the team (or robot 1 alone): the rows the outcome table shows. */
function simulated(texts) {
  const robots = texts.map((text, i) => ({ program: lang.parse(text), start: STARTS[i] }));
  return runRobots({ arena: 'colour', robots, steps: STEPS }).robots.map((r) => ({
    goalReached: r.goalReached ? 'yes' : 'no', steps: String(r.steps), moves: String(r.moves), turns: String(r.turns), bumps: String(r.bumps),
  }));
}

/** A robot part's outcome table: row key → [on the robot, in the simulator]. */
function outcomeRows(prefix) {
  return Object.fromEntries([...document.querySelectorAll(`#${prefix}-outcome-rows tr`)].map((tr) => [tr.dataset.outcome, [tr.cells[1].textContent, tr.cells[2].textContent]]));
}

describeInBrowser('two robots in the robot panel', () => {
  const app = useAppHost();
  let emulator = null;
  afterAll(async () => {
    if (emulator) await stopChild(emulator);
  });

  test('two NXTs of one emulated arena, each its own complete part of the panel, see each other and play their own tabs\' programs at once', async () => {
    const started = await startEmulatorCli(['--ideal', '--arena', 'colour', '--bricks', '2', '--name', 'Brick1', '--name', 'Brick2',
      ...STARTS.flatMap((s) => ['--start', `${s.x},${s.y},${s.heading}`])]);
    emulator = started.child;
    const bricks = started.info.bricks.map((b) => b.path);
    const { page, errors } = await openApp(app.browser, app.host.url);
    page.setDefaultTimeout(60000);
    await page.locator('#steps-input').fill(String(STEPS));
    await page.locator('#steps-input').dispatchEvent('change');
    await page.locator('#code-text').fill(FIRST);
    await page.locator('#code-text').blur();
    await page.getByRole('button', { name: 'Add a robot' }).click();
    await page.getByLabel('Same program as Robot 1').uncheck();
    await page.locator('#code-text').fill(SECOND);
    await page.locator('#code-text').blur();
    // Robot 2 stands where the emulator put its brick.
    for (const [label, value] of [['Start x (cm)', STARTS[1].x], ['Start y (cm)', STARTS[1].y], ['Facing (°)', STARTS[1].heading]]) {
      await page.getByLabel(label).fill(String(value));
      await page.getByLabel(label).press('Enter');
    }

    await page.locator('#btn-connect').click();
    const panel = page.getByRole('region', { name: 'Robot', exact: true });
    await panel.locator('#rb-port').fill(bricks[0]);
    await panel.locator('#rb-connect').click();
    await page.waitForFunction(() => /^Connected to/.test(document.getElementById('rb-status').textContent));
    // NXT 2's part: the first one's is hidden meanwhile, so every control on show has a name of its own.
    await panel.getByRole('tab', { name: 'NXT 2' }).click();
    await expect(page.locator('#rb-part-1').isHidden()).resolves.toBe(true);
    await expect(panel.getByRole('heading', { name: 'Second robot (runs robot 2\'s program)' }).isVisible()).resolves.toBe(true);
    await panel.locator('#rb2-port').fill(bricks[1]);
    await panel.locator('#rb2-connect').click();
    await page.waitForFunction(() => /^Connected to/.test(document.getElementById('rb2-status').textContent));
    expect(await page.locator('#rb2-status').textContent()).toBe(`Connected to ${bricks[1]}.`);
    expect(await page.locator('#rb-status').textContent()).toMatch(/^Connected to/); // the first link is untouched
    expect(await page.evaluate(repeatedNames)).toEqual([]);

    // Each robot's own monitors: in one arena each brick's ultrasonic sensor sees the other, 50 cm
    // centre to centre less two body radii and the sensor's offset: 34 cm (alone, each would see a wall).
    const distance = (prefix) => page.evaluate((p) => document.querySelector(`#${p}-monitor-list [data-monitor="distance"] dd`).textContent, prefix);
    await page.waitForFunction(() => document.querySelector('#rb2-monitor-list [data-monitor="distance"] dd').textContent === '34 cm');
    expect(await distance('rb')).toBe('34 cm');
    await expect(page.locator('#rb2-monitor-list [data-monitor="battery"] dd').textContent()).resolves.toMatch(/V/);
    // Its own calibration: the check reads NXT 2's colour sensor.
    await panel.locator('#rb2-cal-check').click();
    await page.waitForFunction(() => document.getElementById('rb2-cal-words').textContent !== '');

    // Play on robot (NXT 2's tab is open) starts both robots, each with its own tab's program.
    await panel.locator('#rb2-play').click();
    await page.locator('#rb-outcome').waitFor({ state: 'attached' });
    await page.waitForFunction(() => !document.getElementById('rb-outcome').hidden && !document.getElementById('rb2-outcome').hidden);
    const [team1, team2] = simulated([FIRST, SECOND]);
    const [alone1] = simulated([FIRST]);
    expect(team1).not.toEqual(alone1); // robot 2 in the way changes what robot 1 does
    for (const [prefix, expected] of [['rb', team1], ['rb2', team2]]) {
      const rows = await page.evaluate(outcomeRows, prefix);
      for (const [key, value] of Object.entries(expected)) expect([key, rows[key]]).toEqual([key, [value, value]]);
    }
    expect(Number(team1.turns)).toBeGreaterThan(0);
    // Both robots over the one arena: each link's ghost is drawn on its own layer, in its own colour.
    const inked = await page.evaluate(() => [...document.querySelectorAll('canvas.rb-ghost')].map((canvas) => {
      const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
      const seen = { orange: 0, violet: 0 };
      for (let i = 0; i < data.length; i += 4) {
        if (data[i + 3] < 200) continue; // the solid odometry path and ring, not the dashed simulated one
        if (data[i] > 200 && data[i + 1] > 90 && data[i + 1] < 160 && data[i + 2] < 60) seen.orange += 1;
        if (data[i] > 120 && data[i] < 200 && data[i + 1] < 80 && data[i + 2] > 170) seen.violet += 1;
      }
      return seen;
    }));
    expect(inked).toHaveLength(2);
    expect(inked[0].orange).toBeGreaterThan(50);
    expect(inked[1].violet).toBeGreaterThan(50);

    // NXT 2's own drive pad moves NXT 2 (its log says so), not NXT 1.
    const firstLog = await page.locator('#rb-log li').count();
    await panel.getByRole('button', { name: 'Forward' }).click();
    await page.waitForFunction(() => /^Forward → /.test(document.querySelector('#rb2-log li:last-child')?.textContent || ''));
    expect(await page.locator('#rb-log li').count()).toBe(firstLog);
    await panel.getByRole('tab', { name: 'NXT 1' }).click();
    await expect(page.locator('#rb-part-2').isHidden()).resolves.toBe(true);
    expect(await page.evaluate(repeatedNames)).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });
});
