'use strict';
// What stopped a first lesson (issue 12, points 1-4), replayed in Chromium against `npm run web`:
// an edited arena left behind by New, a restored autosave that forgot its file, examples that
// opened with too few steps, and the Text view that dropped comments and hid its errors from Run.
const fs = require('fs');
const path = require('path');
const { getArena } = require('../../sim/arenas');
const { createGridWorld } = require('../../sim/grid-world');
const { makeProfile } = require('../../sim/profile');
const { describeInBrowser, useAppHost, openApp, ROOT } = require('./support/browser');

jest.setTimeout(90000);


const state = (page) => page.evaluate(() => window.evobotStudio.session.state);

async function runToEnd(page) {
  await page.locator('#speed-input').fill('6');
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
}

async function typeProgram(page, text) {
  await page.locator('#code-text').fill(text);
  await page.locator('#code-text').blur();
}

async function saveAs(page, name) {
  await page.getByRole('button', { name: 'Save as…' }).click();
  await page.getByRole('textbox', { name: 'Project name' }).fill(name);
  await page.keyboard.press('Enter');
  await page.waitForFunction((file) => window.evobotStudio.session.state.fileName === file && !window.evobotStudio.session.state.dirty, `${name}.evobot`);
}

/** Reloads once the edits are in the autosave slot, as after closing the laptop lid. */
async function reloadAfterAutosave(page) {
  await page.waitForFunction(() => window.evobotStudio.session.state.autosaved);
  await page.evaluate(() => window.evobotStudio.session.flushAutosave());
  await page.reload();
  await page.waitForFunction(() => window.evobotStudio && window.evobotStudio.session.state.autosaved);
}

/** A fresh page on a fresh projects folder state (each test starts where a child would). */
async function freshApp(app) {
  fs.rmSync(path.join(app.projectsDir, '.evobot-autosave.json'), { force: true });
  return openApp(app.browser, app.host.url);
}

describeInBrowser('a first lesson', () => {
  const app = useAppHost();

  test('an edited arena stays with its project: New falls back to a built-in arena, and a reload opens', async () => {
    const { page, errors } = await freshApp(app);
    await page.locator('#btn-arena-pick').click();
    await page.getByRole('dialog').getByRole('button', { name: 'Maze I', exact: true }).click();
    await page.getByRole('button', { name: 'Edit arena' }).click();
    await page.getByRole('button', { name: 'Use this arena' }).click();
    await expect(page.locator('#arena-title').textContent()).resolves.toBe('Maze I (mine)');
    await saveAs(page, 'my maze');
    expect(JSON.parse(fs.readFileSync(path.join(app.projectsDir, 'my maze.evobot'), 'utf8')).arena).toMatchObject({ name: 'maze1-mine', custom: { name: 'maze1-mine' } });

    await page.getByRole('button', { name: 'New', exact: true }).click();
    await page.waitForFunction(() => window.evobotStudio.session.state.fileName === null);
    expect(await page.evaluate(() => window.evobotStudio.doc.project.arena)).toEqual({ name: 'maze1', custom: null });
    await expect(page.locator('#arena-title').textContent()).resolves.toBe('Maze I');
    await typeProgram(page, 'forward');
    await runToEnd(page);
    expect(await page.locator('#counters [data-counter="cSteps"] dd').textContent()).toBe('300');

    await reloadAfterAutosave(page);
    await expect(page.locator('#arena-title').textContent()).resolves.toBe('Maze I');
    expect(await page.locator('#code-text').inputValue()).toBe('forward\n');
    expect(errors).toEqual([]);
    await page.close();
  });

  test('a restored autosave keeps its file name and saved state; Save never writes over a file it did not open', async () => {
    const { page, errors } = await freshApp(app);
    await saveAs(page, 'lesson1');
    await typeProgram(page, 'forward\nright');
    await reloadAfterAutosave(page);
    await expect(page.locator('#project-name').textContent()).resolves.toBe('lesson1');
    await expect(page.locator('#dirty-mark').isVisible()).resolves.toBe(true);
    expect(await page.title()).toBe('● lesson1 – Evobot Studio');
    expect(await state(page)).toMatchObject({ fileName: 'lesson1.evobot', dirty: true });
    // Save writes the file it came from (the one the child chose) ...
    await page.getByRole('button', { name: 'Save', exact: true }).click();
    await page.waitForFunction(() => !window.evobotStudio.session.state.dirty);
    expect(JSON.parse(fs.readFileSync(path.join(app.projectsDir, 'lesson1.evobot'), 'utf8')).program.text).toBe('forward\nright\n');

    // ... and asks before replacing it when someone else changed it meanwhile.
    await typeProgram(page, 'left');
    await reloadAfterAutosave(page);
    const other = path.join(app.projectsDir, 'lesson1.evobot');
    fs.writeFileSync(other, fs.readFileSync(other, 'utf8').replace('forward\\nright', 'right\\nright'));
    await page.getByRole('button', { name: 'Save', exact: true }).click();
    await expect(page.getByRole('dialog').textContent()).resolves.toMatch(/lesson1\.evobot/);
    await page.getByRole('dialog').getByRole('button', { name: 'Cancel' }).click();
    expect(fs.readFileSync(other, 'utf8')).toMatch('right\\nright');
    expect(errors).toEqual([]);
    await page.close();
  });

  test('every example opens with the settings that show what its name promises', async () => {
    const { page, errors } = await freshApp(app);
    const files = fs.readdirSync(path.join(ROOT, 'examples')).filter((f) => /\.(txt|evobot)$/.test(f));
    for (const file of files) {
      await page.getByRole('button', { name: 'Examples' }).click();
      const discard = page.getByRole('button', { name: 'Continue without saving' });
      await page.getByRole('dialog').waitFor();
      if (await discard.count()) await discard.click();
      await page.getByRole('dialog').getByRole('button', { name: new RegExp(file.replace('.', '\\.')) }).click();
      await runToEnd(page);
      const outcome = await page.evaluate(() => {
        const { runControls, doc } = window.evobotStudio;
        const { goalReached, foodEaten, moves } = runControls.player.episode.result;
        return { arena: doc.project.arena.name, goalReached, foodEaten, moves };
      });
      const arena = getArena(outcome.arena);
      const food = arena.kind === 'grid' ? createGridWorld(arena, makeProfile()).foodTotal : 0;
      // A maze solution reaches its goal, the ant eats every pellet; every example moves.
      if (/solution/.test(file)) expect({ file, goal: outcome.goalReached }).toEqual({ file, goal: true });
      if (food > 0) expect({ file, eaten: outcome.foodEaten }).toEqual({ file, eaten: food });
      expect(outcome.moves).toBeGreaterThan(0);
    }
    expect(errors).toEqual([]);
    await page.close();
  });

  test('comments survive text edits where their block survives; a text error blocks Run and says so', async () => {
    const { page, errors } = await freshApp(app);
    await typeProgram(page, 'forward\nright');
    await page.waitForFunction(() => window.evobotStudio.editor.workspace.getAllBlocks(false).some((b) => b.type === 'evobot_right'));
    await page.evaluate(() => {
      const ws = window.evobotStudio.editor.workspace;
      ws.getAllBlocks(false).find((b) => b.type === 'evobot_right').setCommentText('turn here');
    });
    // A line typed above the commented block and one changed below it: the comment stays on "right".
    await typeProgram(page, 'left\nforward\nright\nforward');
    await page.waitForFunction(() => window.evobotStudio.editor.workspace.getAllBlocks(false).filter((b) => b.type === 'evobot_forward').length === 2);
    const comments = () => page.evaluate(() => window.evobotStudio.editor.workspace.getAllBlocks(true)
      .filter((b) => b.getCommentText()).map((b) => [b.type, b.getCommentText()]));
    expect(await comments()).toEqual([['evobot_right', 'turn here']]);
    // Its block gone, the comment goes with it.
    await typeProgram(page, 'left\nforward');
    await page.waitForFunction(() => !window.evobotStudio.editor.workspace.getAllBlocks(false).some((b) => b.type === 'evobot_right'));
    expect(await comments()).toEqual([]);

    await page.locator('#code-text').fill('repeat 3 [ forward');
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await expect(page.locator('#arena-message').textContent()).resolves.toMatch(/The text has a problem/);
    expect(await page.evaluate(() => window.evobotStudio.runControls.player.episode)).toBeFalsy();
    expect(errors).toEqual([]);
    await page.close();
  });
});
