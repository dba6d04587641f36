'use strict';
// The robot panel end to end: Chromium against `npm run web`, a brick emulated by
// `evobot nxt emulate` over a real pty, connected by port through the panel. Playing the
// Maze III solution on it shows the outcome `evobot run` computes; killing the emulator mid-run
// shows a clear message and leaves the panel usable.
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const {
  describeInBrowser, startWebHost, stopChild, launchBrowser, tempProjectsDir, openApp, screenshot, ROOT,
} = require('./support/browser');
const { readGhost } = require('./support/ghost');
const { startEmulatorCli } = require('../nxt/support/emulator-cli');

jest.setTimeout(90000);

const EVOBOT = path.join(ROOT, 'bin', 'evobot.js');
// A 400-step budget: the Maze III solution reaches the goal at step 326, the robot exactly as the
// simulator (they share the drive train: docs/nxt.md, "same outcome").
const STEPS = 400;
const SOLUTION = fs.readFileSync(path.join(ROOT, 'examples', 'maze3-solution.txt'), 'utf8');

const startEmulator = (args) => startEmulatorCli(['--ideal', ...args]);

function evobotRun(arena, programText, steps) {
  const file = path.join(projectsDir, 'program.txt');
  fs.writeFileSync(file, programText);
  return JSON.parse(execFileSync(process.execPath, [EVOBOT, 'run', '--arena', arena, '--program', file, '--steps', String(steps), '--json'], { encoding: 'utf8' }));
}

const panel = () => page.getByRole('region', { name: 'Robot', exact: true });

async function setMaxSteps(steps) {
  await page.locator('#steps-input').fill(String(steps));
  await page.locator('#steps-input').dispatchEvent('change');
}

async function connectByPort(devicePath) {
  await panel().locator('input[name="rb-how"][value="port"]').check();
  await panel().locator('#rb-port').fill(devicePath);
  await panel().getByRole('button', { name: 'Connect', exact: true }).click();
  await page.waitForFunction(() => /^Connected to/.test(document.getElementById('rb-status').textContent));
}

async function shownOutcome() {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#rb-outcome-rows tr')]
    .map((tr) => [tr.dataset.outcome, [...tr.querySelectorAll('td')].map((td) => td.textContent)])));
}

let projectsDir;
let host;
let browser;
let page;
let pageErrors;
const emulators = [];
let mazerPath; // the first emulated brick's device, which stays up for the whole file

describeInBrowser('the robot panel', () => {
  beforeAll(async () => {
    projectsDir = tempProjectsDir();
    host = await startWebHost(projectsDir);
    browser = await launchBrowser();
    ({ page, errors: pageErrors } = await openApp(browser, host.url));
    await page.getByRole('button', { name: 'Examples' }).click();
    await page.getByRole('dialog').getByRole('button', { name: /maze3-solution\.txt/ }).click();
    await setMaxSteps(STEPS);
    await page.locator('#btn-connect').click();
    await panel().waitFor();
  });

  afterAll(async () => {
    for (const child of emulators) await stopChild(child);
    if (browser) await browser.close();
    if (host) await host.stop();
    fs.rmSync(projectsDir, { recursive: true, force: true });
  });

  test('a wrong port is named, with what to check, and no connection is pretended', async () => {
    await panel().locator('#rb-port').fill('/dev/evobot-no-such-port');
    await panel().getByRole('button', { name: 'Connect', exact: true }).click();
    await page.waitForFunction(() => !document.getElementById('rb-diagnostics').hidden);
    await expect(panel().getByRole('alert').textContent()).resolves.toMatch(/could not connect to port \/dev\/evobot-no-such-port/);
    await expect(panel().locator('#rb-hints li').count()).resolves.toBeGreaterThan(3);
    await expect(panel().getByRole('button', { name: 'Play on robot' }).isDisabled()).resolves.toBe(true);
    await panel().locator('#rb-pairing summary').click();
    await expect(panel().getByText(/PIN 1234/).first().isVisible()).resolves.toBe(true);
  });

  test('plays the Maze III solution on the emulated NXT over a pty with the outcome of evobot run', async () => {
    const { child, info } = await startEmulator(['--arena', 'maze3', '--speed', '50', '--name', 'MAZER']);
    emulators.push(child);
    mazerPath = info.path;
    await connectByPort(info.path);
    await expect(page.locator('#rb-monitor-list [data-monitor="battery"] dd').textContent()).resolves.toMatch(/\d\.\d\d V/);
    await panel().getByRole('button', { name: 'Play on robot' }).click();
    await page.waitForFunction(() => !document.getElementById('rb-outcome').hidden, null, { timeout: 120000 });
    const expected = evobotRun('maze3', SOLUTION, STEPS);
    expect(expected).toMatchObject({ goalReached: true, steps: 326 });
    const shown = await shownOutcome();
    const yesNo = (v) => (v ? 'yes' : 'no');
    expect(shown).toEqual({
      goalReached: [yesNo(expected.goalReached), yesNo(expected.goalReached)],
      steps: [String(expected.steps), String(expected.steps)],
      moves: [String(expected.moves), String(expected.moves)],
      turns: [String(expected.turns), String(expected.turns)],
      obstaclesDetected: [String(expected.obstaclesDetected), String(expected.obstaclesDetected)],
      bumps: [String(expected.bumps), String(expected.bumps)],
    }); // no fitness row: the page is at the beginner level (the expert's has it, jsdom robot panel test)
    await expect(panel().locator('#rb-play-message').textContent()).resolves.toMatch(/same as the simulator/);
    // The ghost: one odometry pose per step (plus the start) drawn over the arena, ending where the simulator's robot ends.
    const ghost = await readGhost(page);
    expect(ghost.simPoses).toBe(expected.steps + 1);
    expect(ghost.poses).toBeGreaterThan(expected.moves / 2);
    expect(ghost.drawn).toBeGreaterThan(500);
    // Odometry (RotationCount dead reckoning) ends within 2 cm of the simulated end pose, as in
    // tests/nxt/pty.test.js: at the run's two bumps the wheels slip against the wall until the robot
    // has seen the bumper and they have stopped, and odometry counts that slip.
    const [x, y] = expected.path[expected.path.length - 1];
    expect(Math.hypot(ghost.last.x - x, ghost.last.y - y)).toBeLessThan(2);
    if (process.env.UPDATE_SCREENSHOTS === '1') await page.screenshot({ path: path.join(ROOT, 'docs', 'screenshots', 'robot-maze3-played.png') });
    else await screenshot(page, 'robot-maze3-played');
  }, 180000);

  test('drives with the arrow keys, prints the state to the log', async () => {
    const before = await page.evaluate(() => window.evobotStudio.robotPanel.state.robotPath.length);
    await panel().locator('#rb-drive-pad').focus();
    await page.keyboard.press('ArrowLeft');
    await page.waitForFunction((n) => window.evobotStudio.robotPanel.state.robotPath.length > n && !window.evobotStudio.robotPanel.state.driving, before);
    await panel().getByRole('button', { name: 'Print state' }).click();
    await page.waitForFunction(() => /wheels turned/.test(document.getElementById('rb-log').lastElementChild.textContent)); // the beginner's word for tacho
    await expect(page.locator('#rb-monitor-list [data-monitor="colour"] .rb-swatch').count()).resolves.toBe(1);
  });

  test('killing the emulator mid-run shows a clear message, the panel does not hang, and a reconnect works', async () => {
    // A brick of its own, at twice real time: the 292-step run takes far longer than the kill needs,
    // so the run cannot finish first however slow the machine is.
    const slow = await startEmulator(['--arena', 'maze3', '--speed', '2', '--name', 'SLOWPOKE']);
    emulators.push(slow.child);
    await setMaxSteps(300);
    await connectByPort(slow.info.path);
    await panel().getByRole('button', { name: 'Play on robot' }).click();
    await page.waitForFunction(() => Number(document.querySelector('#rb-monitor-list [data-monitor="step"] dd').textContent) >= 3, null, { timeout: 30000 });
    await stopChild(slow.child); // SIGTERM: the emulator removes its pty, as a brick switched off
    await page.waitForFunction(() => /run on the robot stopped: the connection to the robot was lost/.test(document.getElementById('rb-play-message').textContent), null, { timeout: 20000 })
      .catch(async (err) => { throw new Error(`${err.message}\nthe panel said: ${await page.locator('#rb-play-message').textContent()}`); });
    await expect(panel().locator('#rb-status').textContent()).resolves.toMatch(/connection was lost|not connected/i);
    await expect(panel().getByRole('button', { name: 'Play on robot' }).isDisabled()).resolves.toBe(true);
    await expect(panel().getByRole('button', { name: 'Connect', exact: true }).isEnabled()).resolves.toBe(true);
    await expect(panel().locator('#rb-errors').textContent()).resolves.toMatch(/the connection to the NXT is closed/); // the host's words
    // Reconnect: the brick that is still there answers as before.
    await connectByPort(mazerPath);
    await expect(panel().getByRole('button', { name: 'Play on robot' }).isEnabled()).resolves.toBe(true);
    expect(pageErrors).toEqual([]);
  });

  test('tries without a robot: a brick emulated in the host drives in the project\'s arena', async () => {
    await panel().locator('input[name="rb-how"][value="emulated"]').check();
    await panel().locator('#rb-speed').selectOption('20');
    await panel().getByRole('button', { name: 'Connect', exact: true }).click();
    await page.waitForFunction(() => document.getElementById('rb-status').textContent === 'Connected to the robot in the computer (NXT 1).');
    const start = await page.evaluate(() => window.evobotStudio.robotPanel.state.robotPath[0]);
    await panel().getByRole('button', { name: 'Forward', exact: true }).click();
    await page.waitForFunction(() => /^Forward →/.test(document.getElementById('rb-log').lastElementChild.textContent));
    const moved = await page.evaluate(() => window.evobotStudio.robotPanel.state.robotPath.at(-1));
    expect(Math.hypot(moved.x - start.x, moved.y - start.y)).toBeCloseTo(5, 0);
    // In German at the beginner level the status names the emulated brick, and the colour monitor
    // says the colour's German name beside its swatch, with no RGB numbers.
    await page.locator('#language-select').selectOption('de');
    await expect(page.locator('#rb-status').textContent()).resolves.toBe('Verbunden mit dem Roboter im Computer (NXT 1).'); // the region is "Roboter" now
    const colour = page.locator('#rb-monitor-list [data-monitor="colour"] dd');
    await page.waitForFunction(() => document.querySelector('#rb-monitor-list [data-monitor="colour"] .rb-swatch'));
    const germanColours = Object.entries(require('../../blocks/msg/de.json')).filter(([key]) => /^EVOBOT_COLOUR_[A-Z]+$/.test(key)).map(([, name]) => name);
    expect(germanColours).toContain((await colour.textContent()).trim());
    await page.locator('#language-select').selectOption('en');
    await panel().getByRole('button', { name: 'Disconnect', exact: true }).click();
    await page.waitForFunction(() => document.getElementById('rb-status').textContent === 'Not connected.');
    expect(pageErrors).toEqual([]);
  });
});
