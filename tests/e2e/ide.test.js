'use strict';
// The IDE end to end, in real Chromium against `npm run web`: what a child or a teacher does,
// checked against what the headless runner (`evobot run`) computes.
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const {
  describeInBrowser, startWebHost, stopChild, launchBrowser, tempProjectsDir, openApp, screenshot, ROOT,
} = require('./support/browser');
const { dragBlock, programBlockId } = require('./support/blockly-drag');

jest.setTimeout(90000);

/** `evobot run --json` on a program text. */
function evobotRun(arena, programText, steps = 300) {
  const file = path.join(projectsDir, `program-${Date.now()}.txt`);
  fs.writeFileSync(file, programText);
  const out = execFileSync(process.execPath, [path.join(ROOT, 'bin', 'evobot.js'), 'run', '--arena', arena, '--program', file, '--steps', String(steps), '--json'], { encoding: 'utf8' });
  fs.rmSync(file);
  return JSON.parse(out);
}

async function counters(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#counters [data-counter]')]
    .map((item) => [item.dataset.counter, item.querySelector('dd').textContent])));
}

/** The counters say what `evobot run` does; the fitness is shown at the expert level only. */
async function expectCountersToMatch(page, result) {
  const shown = await counters(page);
  expect(shown).toMatchObject({
    cSteps: String(result.steps),
    cMoves: String(result.moves),
    cTurns: String(result.turns),
    cObstacles: String(result.obstaclesDetected),
    cBumps: String(result.bumps),
  });
  const expert = (await page.locator('#level-select').inputValue()) === 'expert';
  expect(shown.cFitness).toBe(expert ? String(result.fitness.maze) : undefined);
  expect(Number(shown.cCodelength)).toBeCloseTo(result.fitness.codelength, 1);
}

/** Runs the current program at the fastest speed and waits for the replay to finish. */
async function runToEnd(page) {
  await page.locator('#speed-input').fill('6');
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
}

/** How many pixels of the arena canvas change when a layer is switched off (counted in the page). */
function pixelsOfLayer(page, checkboxId) {
  return page.evaluate((id) => {
    const canvas = document.getElementById('arena-canvas');
    const grab = () => canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
    const toggle = () => document.getElementById(id).click();
    const withLayer = grab();
    toggle();
    const without = grab();
    toggle();
    let differing = 0;
    for (let i = 0; i < withLayer.length; i += 4) {
      if (withLayer[i] !== without[i] || withLayer[i + 1] !== without[i + 1] || withLayer[i + 2] !== without[i + 2]) differing += 1;
    }
    return differing;
  }, checkboxId);
}

const programText = (page) => page.locator('#code-text').inputValue();

/** Opens the Open dialog, leaving unsaved edits if asked first. */
async function showOpenDialog(page) {
  await page.getByRole('button', { name: 'Open…' }).click();
  const discard = page.getByRole('button', { name: 'Continue without saving' });
  await page.waitForSelector('dialog[open]');
  if (await discard.count()) await discard.click();
  await page.getByRole('dialog').getByText('All projects').waitFor();
}

/** New project (leaving unsaved edits if asked), then waits until the blank program shows. */
async function startNewProject(page) {
  await page.getByRole('button', { name: 'New', exact: true }).click();
  const discard = page.getByRole('button', { name: 'Continue without saving' });
  await page.waitForFunction(() => document.querySelector('dialog[open]') || window.evobotStudio.session.state.fileName === null);
  if (await discard.count()) await discard.click();
  await page.waitForFunction(() => window.evobotStudio.session.state.fileName === null && !window.evobotStudio.session.state.dirty &&
    window.evobotStudio.editor.workspace.getAllBlocks(false).length === 1);
}
const blockTypes = (page) => page.evaluate(() => window.evobotStudio.editor.workspace.getAllBlocks(true).map((b) => b.type));

let projectsDir;
let host;
let browser;
let page;
let pageErrors;

describeInBrowser('Evobot Studio in a browser', () => {
  beforeAll(async () => {
    projectsDir = tempProjectsDir();
    host = await startWebHost(projectsDir);
    browser = await launchBrowser();
    ({ page, errors: pageErrors } = await openApp(browser, host.url));
  });

  // A test that failed with a dialog open must not take the next ones down with it.
  beforeEach(async () => {
    if (await page.locator('dialog[open]').count()) await page.keyboard.press('Escape');
  });

  afterAll(async () => {
    if (browser) await browser.close();
    if (host) await host.stop();
    fs.rmSync(projectsDir, { recursive: true, force: true });
  });

  test('names its regions and controls for screen readers', async () => {
    for (const name of ['Blocks', 'Arena', 'Evolve and robot']) await expect(page.getByRole('region', { name, exact: true }).count()).resolves.toBe(1);
    for (const name of ['Run', 'Step', 'Reset', 'Stop', 'Evolve', 'Connect a robot']) await expect(page.getByRole('button', { name, exact: true }).count()).resolves.toBe(1);
    // The robot panel is live: Connect opens it rather than saying "coming soon".
    const connect = page.getByRole('button', { name: 'Connect a robot', exact: true });
    await expect(connect.isDisabled()).resolves.toBe(false);
    await expect(connect.getAttribute('aria-expanded')).resolves.toBe('false');
  });

  test('loads an example, runs it, and shows the numbers `evobot run` prints', async () => {
    await page.getByRole('button', { name: 'Examples' }).click();
    await page.getByRole('dialog').getByRole('button', { name: /maze3-solution\.txt/ }).click();
    expect(await page.evaluate(() => window.evobotStudio.doc.project.arena.name)).toBe('maze3');
    await runToEnd(page);
    const steps = await page.evaluate(() => window.evobotStudio.doc.project.run.steps); // the example's own budget
    const expected = evobotRun('maze3', fs.readFileSync(path.join(ROOT, 'examples', 'maze3-solution.txt'), 'utf8'), steps);
    await expectCountersToMatch(page, expected);
    expect(await pixelsOfLayer(page, 'show-heatmap')).toBeGreaterThan(500);
    expect(await pixelsOfLayer(page, 'show-trail')).toBeGreaterThan(200);
    await screenshot(page, 'example-maze3-finished');
  });

  test('steps one action at a time, highlighting the running block', async () => {
    await page.getByRole('button', { name: 'Reset', exact: true }).click();
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    await page.getByRole('button', { name: 'Step', exact: true }).click();
    const readState = () => {
      const { runControls, editor } = window.evobotStudio;
      const frame = runControls.player.frame;
      const selected = frame && editor.workspace.getBlockById(frame.nodeId);
      return { index: runControls.player.index, step: frame && frame.step, highlighted: Boolean(selected && selected.getSvgRoot().classList.contains('blocklyHighlighted')) };
    };
    // The step and its highlight land asynchronously (the sim answers by message, Blockly repaints): wait for them.
    await page.waitForFunction(() => {
      const { runControls, editor } = window.evobotStudio;
      const frame = runControls.player.frame;
      const selected = frame && editor.workspace.getBlockById(frame.nodeId);
      return runControls.player.index === 1 && selected && selected.getSvgRoot().classList.contains('blocklyHighlighted');
    }, null, { timeout: 10000 }).catch(() => {});
    expect(await page.evaluate(readState)).toMatchObject({ index: 1, step: 2, highlighted: true });
    expect((await counters(page)).cSteps).toBe('2');
  });

  test('typing text changes the blocks', async () => {
    await startNewProject(page);
    const text = page.locator('#code-text');
    await text.fill('repeat 3 [ forward ]\nright');
    await text.blur();
    await page.waitForFunction(() => window.evobotStudio.editor.workspace.getAllBlocks(false).some((b) => b.type === 'evobot_repeat'));
    expect(await blockTypes(page)).toEqual(expect.arrayContaining(['evobot_program', 'evobot_repeat', 'evobot_forward', 'evobot_right']));
    expect(await page.locator('#code-status').textContent()).toBe('The blocks and the text agree.');
    await text.fill('repeat 3 [ forward');
    await text.blur();
    await expect(page.locator('#code-status').textContent()).resolves.toMatch(/^Text problem: line 1, col \d+: expected/);
    expect(await blockTypes(page)).toContain('evobot_repeat');
  });

  test('adds a block with the keyboard only', async () => {
    // Blockly opens a flyout and starts a keyboard move a moment after the key: wait for each, as a person would.
    const toToolbox = async () => {
      await page.keyboard.press('t');
      await page.waitForFunction(() => Boolean(document.activeElement && document.activeElement.closest('.blocklyToolbox, .blocklyToolboxDiv')));
    };
    const intoFlyout = async () => {
      await page.keyboard.press('ArrowRight');
      await page.waitForFunction(() => Boolean(document.activeElement && document.activeElement.closest('.blocklyFlyout')));
    };
    const take = async () => {
      await page.keyboard.press('Enter');
      await page.waitForFunction(() => window.evobotStudio.Blockly.KeyboardMover.mover.isMoving());
    };
    await startNewProject(page);
    await page.locator('#language-select').focus();
    await page.keyboard.press('Tab'); // into the toolbox
    expect(await page.evaluate(() => document.getElementById('blocks').contains(document.activeElement))).toBe(true);
    await page.keyboard.press('w'); // the workspace
    await page.keyboard.press('ArrowDown'); // the program block
    await page.keyboard.press('ArrowDown'); // its "do" connection
    await toToolbox(); // the toolbox, Motion first
    await intoFlyout(); // "move forward"
    await take();
    const hint = page.locator('.blocklyToast', { hasText: 'Use the arrow keys' });
    await expect(hint.count()).resolves.toBe(1);
    await page.keyboard.press('Enter'); // put it on the connection
    await page.waitForFunction(() => document.getElementById('code-text').value.trim() === 'forward');
    // The hint has done its job; the live region says where the block went.
    await hint.waitFor({ state: 'detached' });
    const status = page.locator('#blocks-status');
    await expect(status.getAttribute('role')).resolves.toBe('status');
    await page.waitForFunction(() => /^“move forward” is now inside “when the robot starts/.test(document.getElementById('blocks-status').textContent));
    await screenshot(page, 'keyboard-added-block');
    // The next block goes after it, at the cursor the drop left on it.
    await toToolbox();
    await intoFlyout();
    await page.keyboard.press('ArrowDown'); // "move back"
    await take();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => document.getElementById('code-text').value === 'forward\nbackward\n');
    await page.waitForFunction(() => document.getElementById('blocks-status').textContent === '“move back” is now after “move forward”.');
    // A question block has no place in a list of moves: it lands on its own, and that is said.
    await toToolbox();
    await page.keyboard.press('ArrowDown'); // Sensing
    await intoFlyout();
    await take();
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => /on its own/.test(document.getElementById('blocks-status').textContent));
    await expect(status.textContent()).resolves.toMatch(/^“obstacle ahead\?” is on the workspace on its own/);
    await expect(page.locator('.blocklyToast').count()).resolves.toBe(0);
    expect(await page.evaluate(() => window.evobotStudio.editor.workspace.getTopBlocks(true).map((b) => b.type))).toEqual(['evobot_program', 'evobot_obstacle_ahead']);
  });

  test('builds the subsumption roamer from blocks, runs it in the colour arena, saves and reopens it', async () => {
    await startNewProject(page);
    await page.locator('#level-select').selectOption('expert');
    const program = await programBlockId(page);
    // avoid-obstacles subsumes stay-on-this-colour, which subsumes explore.
    const avoid = await dragBlock(page, 'Control', 'evobot_ifelse', { blockId: program, input: 'DO' });
    await dragBlock(page, 'Sensing', 'evobot_obstacle_ahead', { blockId: avoid, input: 'COND' });
    await dragBlock(page, 'Motion', 'evobot_right', { blockId: avoid, input: 'DO' });
    const stay = await dragBlock(page, 'Control', 'evobot_ifelse', { blockId: avoid, input: 'ELSE' });
    const colour = await dragBlock(page, 'Sensing', 'evobot_colour_ahead', { blockId: stay, input: 'COND' });
    const turnBack = await dragBlock(page, 'Motion', 'evobot_left_by', { blockId: stay, input: 'ELSE' });
    const explore = await dragBlock(page, 'Control', 'evobot_if', { blockId: stay, input: 'DO' });
    const not = await dragBlock(page, 'Numbers and logic', 'evobot_not', { blockId: explore, input: 'COND' });
    await dragBlock(page, 'Sensing', 'evobot_bumped', { blockId: not, input: 'BOOL' });
    await dragBlock(page, 'Motion', 'evobot_forward', { blockId: explore, input: 'DO' });
    // The robot starts on violet: stay on violet (pick it in the colour block's menu).
    await page.evaluate((id) => window.evobotStudio.editor.workspace.getBlockById(id).getInput('COLOUR').connection.targetBlock().getField('COLOUR').showEditor(), colour);
    await page.getByRole('option', { name: /violet/i }).click();
    // Turn back by 45 degrees: click the angle and type the number, as in any block field.
    await page.evaluate((id) => window.evobotStudio.editor.workspace.getBlockById(id).getInput('ANGLE').connection.targetBlock().getField('ANGLE').showEditor(), turnBack);
    await page.keyboard.press('Control+A');
    await page.keyboard.type('45');
    await page.keyboard.press('Enter');
    const expectedText = 'ifelse obstacle-ahead? [\n  right\n] [\n  ifelse colour-ahead? violet [\n    if not bumped? [ forward ]\n  ] [\n    left 45\n  ]\n]\n';
    await page.waitForFunction((t) => document.getElementById('code-text').value === t, expectedText);

    await page.locator('#btn-arena-pick').click();
    await page.getByRole('dialog').getByRole('button', { name: 'Colour arena' }).click();
    await runToEnd(page);
    await expectCountersToMatch(page, evobotRun('colour', expectedText));
    expect(await pixelsOfLayer(page, 'show-heatmap')).toBeGreaterThan(500);
    expect(await pixelsOfLayer(page, 'show-trail')).toBeGreaterThan(200);

    await page.getByRole('button', { name: 'Save as…' }).click();
    await page.getByRole('textbox', { name: 'Project name' }).fill('Roamer');
    await page.keyboard.press('Enter');
    await page.waitForFunction(() => window.evobotStudio.session.state.fileName === 'Roamer.evobot' && !window.evobotStudio.session.state.dirty);
    await screenshot(page, 'roamer-colour-arena');
    expect(JSON.parse(fs.readFileSync(path.join(projectsDir, 'Roamer.evobot'), 'utf8'))).toMatchObject({
      format: 'evobot-project', version: 1, title: 'Roamer', arena: { name: 'colour' }, program: { text: expectedText },
    });

    await startNewProject(page);
    expect(await programText(page)).toBe('');
    await showOpenDialog(page);
    await page.getByRole('dialog').getByRole('button', { name: /^Roamer/ }).first().click();
    await page.waitForFunction((t) => document.getElementById('code-text').value === t, expectedText);
    expect(await page.locator('#arena-title').textContent()).toBe('Colour arena');
    expect((await blockTypes(page)).filter((t) => t.startsWith('evobot_')).length).toBeGreaterThanOrEqual(11);
  });

  test('switches language, blocks included', async () => {
    await page.locator('#language-select').selectOption('de');
    await expect(page.getByRole('button', { name: 'Start', exact: true }).count()).resolves.toBe(1);
    await expect(page.getByRole('treeitem', { name: 'Bewegung' }).count()).resolves.toBe(1);
    await expect(page.getByRole('region', { name: 'Blöcke' }).count()).resolves.toBe(1);
    await screenshot(page, 'german');
    await page.locator('#language-select').selectOption('en');
    await expect(page.getByRole('treeitem', { name: 'Motion' }).count()).resolves.toBe(1);
  });

  test('imports and exports arenas, saves the view as a PNG, and refuses bad settings clearly', async () => {
    const arena = {
      format: 'evobot-arena', version: 1, name: 'box', title: 'Little box', kind: 'continuous', width: 100, height: 80,
      cellSize: 10, boundary: { colour: 'red' }, walls: [{ shape: 'rect', x: 40, y: 20, w: 5, h: 40, colour: 'green' }],
      start: [{ x: 15, y: 40, heading: 0 }],
    };
    const pick = (name, data) => ({ name, mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(data)) });
    await page.locator('#arena-file').setInputFiles(pick('box.json', { ...arena, walls: [{ ...arena.walls[0], w: 'ten' }] }));
    await expect(page.getByRole('dialog').textContent()).resolves.toMatch('box.json: walls[0].w: expected a positive number, got "ten"');
    await page.getByRole('dialog').getByRole('button', { name: 'Cancel' }).click();
    expect(await page.locator('#arena-title').textContent()).toBe('Colour arena');

    await page.locator('#arena-file').setInputFiles(pick('box.json', arena));
    await page.waitForFunction(() => document.getElementById('arena-title').textContent === 'Little box');
    await page.locator('#code-text').fill('ifelse obstacle-ahead? [ right ] [ forward ]');
    await page.locator('#code-text').blur();
    await runToEnd(page);
    expect(Number((await counters(page)).cSteps)).toBeGreaterThan(0);

    const [arenaDownload] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export arena' }).click()]);
    expect(arenaDownload.suggestedFilename()).toBe('box.json');
    expect(JSON.parse(fs.readFileSync(await arenaDownload.path(), 'utf8'))).toMatchObject({ name: 'box', title: 'Little box', walls: [{ w: 5 }] });
    const [picture] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save picture' }).click()]);
    expect(picture.suggestedFilename()).toMatch(/-box\.png$/);
    expect(fs.readFileSync(await picture.path()).subarray(1, 4).toString()).toBe('PNG');

    await page.locator('#steps-input').fill('0');
    await page.locator('#steps-input').dispatchEvent('change');
    await expect(page.getByRole('alert').textContent()).resolves.toMatch('Max steps must be a whole number from 1 to 100000');
    await page.locator('#steps-input').fill('50');
    await page.locator('#steps-input').dispatchEvent('change');
    await runToEnd(page);
    expect((await counters(page)).cSteps).toBe('50');

    await page.locator('#btn-arena-pick').click();
    await page.getByRole('dialog').getByRole('button', { name: 'Colour arena' }).click();
  });

  test('edits an arena: draws a wall, undoes it, draws it again, draws a new goal, and runs there', async () => {
    await page.locator('#btn-arena-pick').click();
    await page.getByRole('dialog').getByRole('button', { name: 'Colour arena' }).click();
    await page.getByRole('button', { name: 'Edit arena' }).click();
    const canvas = page.locator('.editor-canvas');
    const box = await canvas.boundingBox();
    const at = (fx, fy) => ({ x: box.x + box.width * fx, y: box.y + box.height * fy });
    const dragOnCanvas = async (from, to) => {
      await page.mouse.move(from.x, from.y);
      await page.mouse.down();
      await page.mouse.move(to.x, to.y, { steps: 6 });
      await page.mouse.up();
    };
    const editorWalls = () => page.evaluate(() => window.evobotStudio.doc.project.arena.custom?.walls.length ?? 0);
    await dragOnCanvas(at(0.6, 0.3), at(0.65, 0.7));
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    await dragOnCanvas(at(0.6, 0.3), at(0.65, 0.7));
    await page.getByRole('button', { name: 'Goal', exact: true }).click();
    await dragOnCanvas(at(0.85, 0.8), at(0.95, 0.95));
    await screenshot(page, 'arena-editor');
    await page.getByRole('button', { name: 'Use this arena' }).click();
    expect(await page.locator('#arena-title').textContent()).toBe('Colour arena (mine)');
    expect(await editorWalls()).toBe(1);
    const custom = await page.evaluate(() => window.evobotStudio.doc.project.arena.custom);
    expect(custom).toMatchObject({ name: 'colour-mine', goal: { shape: 'rect' } });
    await page.locator('#code-text').fill('ifelse obstacle-ahead? [ left 30 ] [ forward ]');
    await page.locator('#code-text').blur();
    await runToEnd(page);
    const file = path.join(projectsDir, 'colour-mine.json');
    fs.writeFileSync(file, JSON.stringify(custom));
    const steps = await page.evaluate(() => window.evobotStudio.doc.project.run.steps);
    await expectCountersToMatch(page, evobotRun(file, 'ifelse obstacle-ahead? [ left 30 ] [ forward ]\n', steps));
  });

  test('a damaged or newer project opens with a clear message and is left untouched', async () => {
    const damaged = path.join(projectsDir, 'Broken.evobot');
    fs.writeFileSync(damaged, '{"format": "evobot-project", "version": 1, "title": ');
    const newer = path.join(projectsDir, 'Future.evobot');
    fs.writeFileSync(newer, JSON.stringify({ format: 'evobot-project', version: 7, title: 'x' }));
    const boundBefore = await page.evaluate(() => window.evobotStudio.session.state.fileName);
    for (const [name, message] of [['Broken', /Broken\.evobot is damaged: it is not valid JSON/], ['Future', /saved by a newer Evobot Studio/]]) {
      await showOpenDialog(page);
      await page.getByRole('dialog').getByRole('button', { name: new RegExp(`^${name}`) }).first().click();
      await expect(page.getByRole('dialog').textContent()).resolves.toMatch(message);
      await page.getByRole('dialog').getByRole('button', { name: 'Cancel' }).click();
    }
    expect(fs.readFileSync(damaged, 'utf8')).toBe('{"format": "evobot-project", "version": 1, "title": ');
    expect(await page.evaluate(() => window.evobotStudio.session.state.fileName)).toBe(boundBefore);
  });

  test('after a crash, reopening brings back unsaved work', async () => {
    const text = page.locator('#code-text');
    await text.fill('forward\nleft 30\nforward');
    await text.blur();
    await page.waitForFunction(() => window.evobotStudio.session.state.dirty && window.evobotStudio.session.state.autosaved);
    await stopChild(host.child, 'SIGKILL');
    await page.close();
    host = await startWebHost(projectsDir);
    ({ page, errors: pageErrors } = await openApp(browser, host.url));
    await page.waitForFunction(() => document.getElementById('code-text').value === 'forward\nleft 30\nforward\n');
    await expect(page.getByRole('alert').textContent()).resolves.toMatch(/Welcome back/);
    expect(await page.evaluate(() => window.evobotStudio.session.state)).toMatchObject({ fileName: 'Roamer.evobot', dirty: true });
    expect(pageErrors).toEqual([]);
  });
});
