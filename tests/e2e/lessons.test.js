'use strict';
// Lessons in Chromium against `npm run web` (docs/lessons.md): the welcome screen of a first
// start leads into lesson 1; lesson 2 walked as a child does: its locked starter completed by
// dragging a block from the cut-down toolbox, the hint after two failed tries, Done and Next,
// a wall follower typed as text, Maze II, on to lesson 3; the progress remembered over a reload;
// a teacher's lesson file opened from disk, and a broken one refused with file and field.
const fs = require('fs');
const path = require('path');
const { describeInBrowser, startWebHost, launchBrowser, tempProjectsDir, openApp, screenshot } = require('./support/browser');
const { dragBlock } = require('./support/blockly-drag');

jest.setTimeout(120000);

let host;
let browser;
let page;
let errors;

const panelText = (id) => page.locator(`#lesson-panel #${id}`).textContent();
const view = () => page.evaluate(() => {
  const v = window.evobotStudio.lessons.panel.view;
  return v && { id: v.lesson.id, index: v.index, passed: v.passed, failures: v.failures };
});

async function run() {
  await page.locator('#speed-input').fill('6');
  const before = await page.evaluate(() => window.evobotStudio.lessons.panel.view.failures + (window.evobotStudio.lessons.panel.view.passed ? 1000 : 0));
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  // The panel has judged the run: a failure counted or the step passed.
  await page.waitForFunction((b) => {
    const v = window.evobotStudio.lessons.panel.view;
    return v.failures + (v.passed ? 1000 : 0) !== b || (v.passed && b >= 1000);
  }, before);
}

async function typeProgram(text) {
  await page.locator('#code-text').fill(text);
  await page.locator('#code-text').blur();
}

const toolboxTypes = () => page.evaluate(() => {
  const box = window.evobotStudio.editor.workspace.options.languageTree;
  const types = [];
  const walk = (items) => items.forEach((i) => (i.kind === 'block' ? types.push(i.type) : i.contents && walk(i.contents)));
  walk(box.contents);
  return types.sort();
});

describeInBrowser('lessons in the browser', () => {
  beforeAll(async () => {
    host = await startWebHost(tempProjectsDir());
    browser = await launchBrowser();
    ({ page, errors } = await openApp(browser, host.url, { welcome: true, viewport: { width: 1024, height: 768 } }));
  });

  afterAll(async () => {
    if (browser) await browser.close();
    if (host) await host.stop();
  });

  test('a first start welcomes, and Start lesson 1 opens its first step; the top bar fits at 1024 px', async () => {
    const welcome = page.getByRole('dialog', { name: 'Welcome to Evobot Studio!' });
    await welcome.waitFor();
    await welcome.getByRole('button', { name: 'Start lesson 1' }).click();
    await page.locator('#lesson-panel #ls-title').waitFor();
    expect(await panelText('ls-title')).toBe('1. First moves');
    expect(await panelText('ls-step')).toBe('Step 1 of 2');
    expect(await toolboxTypes()).toEqual(['evobot_backward', 'evobot_forward', 'evobot_left', 'evobot_left_by', 'evobot_program', 'evobot_right', 'evobot_right_by']);
    const fits = await page.evaluate(() => {
      const bar = document.querySelector('.topbar').getBoundingClientRect();
      const button = document.getElementById('btn-lessons').getBoundingClientRect();
      return button.right <= bar.right && button.bottom <= bar.bottom && document.documentElement.scrollWidth <= window.innerWidth;
    });
    expect(fits).toBe(true);
  });

  test('lesson 2: the locked starter, two failed tries bring the hint, the dragged block passes', async () => {
    await page.getByRole('button', { name: 'Lessons', exact: true }).click();
    await page.getByRole('dialog', { name: 'Lessons' }).getByRole('button', { name: /^2\. Walls/ }).click();
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view?.lesson.id === 'walls');
    expect(await panelText('ls-step')).toBe('Step 1 of 3');
    expect(await page.evaluate(() => window.evobotStudio.doc.project.arena.name)).toBe('maze1');
    // The starter's blocks are locked; the program block itself stays movable.
    const locks = await page.evaluate(() => window.evobotStudio.editor.workspace.getAllBlocks(false)
      .filter((b) => !b.isShadow()).map((b) => [b.type, b.isMovable(), b.isDeletable()]).sort());
    expect(locks).toEqual([['evobot_forward', false, false], ['evobot_ifelse', false, false], ['evobot_obstacle_ahead', false, false], ['evobot_program', true, true]]);
    expect(await page.locator('#lesson-panel .ls-show').getAttribute('aria-label')).toBe('Drag “turn right” into “if … else”');

    await run();
    expect(await view()).toMatchObject({ id: 'walls', index: 0, passed: false, failures: 1 });
    expect(await page.locator('#lesson-panel #ls-hint').count()).toBe(0);
    expect(await page.locator('#lesson-panel li[data-kind="goal"]').getAttribute('class')).toBe('ls-fail');
    await run();
    expect(await view()).toMatchObject({ failures: 2 });
    expect(await panelText('ls-hint')).toMatch(/first gap of the “if … else” block/);

    const ifelse = await page.evaluate(() => window.evobotStudio.editor.workspace.getAllBlocks(false).find((b) => b.type === 'evobot_ifelse').id);
    await dragBlock(page, 'Motion', 'evobot_right', { blockId: ifelse, input: 'DO' });
    expect(await page.locator('#code-text').inputValue()).toMatch(/ifelse obstacle-ahead\? \[\s*right\s*\] \[\s*forward\s*\]/);
    await run();
    expect(await view()).toMatchObject({ index: 0, passed: true });
    expect(await panelText('ls-message')).toBe('Done! Well done.');
    await screenshot(page, 'lesson-2-step-1-done');
  });

  test('lesson 2 on: a typed wall follower, Maze II with mixed turns, then lesson 3; progress survives a reload', async () => {
    await page.getByRole('button', { name: 'Next step' }).click();
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view.index === 1);
    expect(await page.locator('#code-text').inputValue()).toBe('');
    await typeProgram('ifelse obstacle-ahead? [ left ] [ forward ]'); // turning left loses the way in Maze I
    await run();
    expect(await view()).toMatchObject({ index: 1, passed: false });
    await typeProgram('ifelse obstacle-ahead? [ right ] [ forward ]');
    await run();
    expect(await view()).toMatchObject({ index: 1, passed: true });

    await page.getByRole('button', { name: 'Next step' }).click();
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view.index === 2);
    expect(await page.evaluate(() => [window.evobotStudio.doc.project.arena.name, window.evobotStudio.doc.project.run.steps])).toEqual(['maze2', 600]);
    await run(); // one kind of turn does not leave Maze II
    expect(await view()).toMatchObject({ index: 2, passed: false });
    await typeProgram('ifelse obstacle-ahead? [ left ] [ forward ] ifelse obstacle-ahead? [ right ] [ forward ] forward'); // the step's text, block by block
    await run();
    expect(await view()).toMatchObject({ index: 2, passed: true });
    expect(await panelText('ls-message')).toBe('Done! Well done. You finished “2. Walls”!');
    await page.getByRole('button', { name: 'Next lesson' }).click();
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view.lesson.id === 'follow-the-line');

    await page.reload();
    // The lesson left open is open again at its step; the welcome was only for the first start.
    await page.waitForFunction(() => window.evobotStudio && window.evobotStudio.lessons.panel.view?.lesson.id === 'follow-the-line');
    expect(await page.getByRole('dialog', { name: 'Welcome to Evobot Studio!' }).count()).toBe(0);
    await page.getByRole('button', { name: 'Lessons', exact: true }).click();
    const list = page.getByRole('dialog', { name: 'Lessons' });
    expect(await list.getByRole('button', { name: /^✓ 2\. Walls/ }).textContent()).toContain('3 of 3 steps done');
    expect(await list.getByRole('button', { name: /^1\. First moves/ }).textContent()).toContain('0 of 2 steps done');
    await list.getByRole('button', { name: 'Cancel' }).click();
  });

  test('lesson 7: Play on robot with the emulated NXT passes the step (the robot check and the goal)', async () => {
    await page.getByRole('button', { name: 'Lessons', exact: true }).click();
    await page.getByRole('dialog', { name: 'Lessons' }).getByRole('button', { name: /^7\. Play it on the robot/ }).click();
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view?.lesson.id === 'play-on-the-robot');
    await run(); // the simulator reaches the goal, but that is not a play on the robot
    expect(await view()).toMatchObject({ passed: false, failures: 1 });
    expect(await page.locator('#lesson-panel li[data-kind="robot"]').getAttribute('class')).toBe('ls-fail');
    await page.locator('#btn-connect').click();
    const robot = page.getByRole('region', { name: 'Robot', exact: true });
    await robot.locator('input[name="rb-how"][value="emulated"]').check();
    await robot.locator('#rb-speed').selectOption('20');
    await robot.getByRole('button', { name: 'Connect', exact: true }).click();
    await page.waitForFunction(() => document.getElementById('rb-status').textContent === 'Connected to the robot in the computer (NXT 1).');
    await robot.getByRole('button', { name: 'Play on robot' }).click();
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view.passed, null, { timeout: 60000 });
    expect(await page.locator('#lesson-panel li.ls-pass').count()).toBe(2);
    await robot.getByRole('button', { name: 'Disconnect', exact: true }).click();
    await robot.getByRole('button', { name: 'Close' }).click();
  });

  test('a teacher\'s lesson file opens from disk; a broken one is refused naming file and field', async () => {
    const dir = tempProjectsDir();
    const good = path.join(dir, 'my-square.json');
    fs.writeFileSync(good, JSON.stringify({
      format: 'evobot-lesson', version: 1, id: 'my-square', title: 'Drive a square',
      steps: [{ text: 'Make four turns without bumping.', start: { arena: 'colour', seed: 1 }, checks: [{ kind: 'turns', atLeast: 4 }, { kind: 'bumps', atMost: 0 }] }],
    }));
    const bad = path.join(dir, 'broken.json');
    fs.writeFileSync(bad, JSON.stringify({ format: 'evobot-lesson', version: 1, id: 'b', title: 'B', steps: [{ text: 'x', start: { arena: 'maze1' }, checks: [{ kind: 'goal', within: 'soon' }] }] }));

    await page.locator('#lesson-file').setInputFiles(bad);
    const refusal = page.getByRole('dialog', { name: 'Cannot open this file' });
    await refusal.waitFor();
    expect(await refusal.locator('.error-text').textContent()).toBe('broken.json: steps[0].checks[0].within: expected a whole number of at least 0, got "soon"');
    await refusal.getByRole('button', { name: 'Cancel' }).click();

    await page.locator('#lesson-file').setInputFiles(good);
    await page.waitForFunction(() => window.evobotStudio.lessons.panel.view?.lesson.id === 'my-square');
    await typeProgram('repeat 4 [ repeat 4 [ forward ] left ]');
    await run();
    expect(await view()).toMatchObject({ id: 'my-square', passed: true });
    expect(errors).toEqual([]);
  });
});
