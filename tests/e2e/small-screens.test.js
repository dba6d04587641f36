'use strict';
// School laptops are 1024-1366 px wide (issue 12, point 5): in every language the page is no
// wider than the window, nothing overlaps, and the main actions are on screen, unclipped.
const fs = require('fs');
const path = require('path');
const { describeInBrowser, useAppHost, openApp, ROOT } = require('./support/browser');

// Pictures for a person to look at; the docs' own come from `npm run screenshots` (tools/screenshots.js).
const SCREENSHOTS = path.join(ROOT, 'test-artifacts');

jest.setTimeout(90000);

const SIZES = [[1024, 768], [1280, 720], [1366, 768]];
const SCHOOL_LAPTOP = { width: 1024, height: 768 };
const LANGUAGES = ['en', 'de', 'fr'];
// The top bar's and the arena's main actions, the project's name and its save state.
const MAIN = ['#project-name', '#btn-new', '#btn-open', '#btn-save', '#btn-save-as', '#btn-examples', '#btn-lessons',
  '#btn-contrast', '#level-select', '#language-select', '#btn-arena-pick', '#btn-run', '#btn-step', '#btn-stop', '#btn-reset',
  '#btn-evolve', '#btn-connect'];

/** The examples' Maze III solution, opened (a long program of many blocks). */
async function openMazeSolution(page) {
  await page.locator('#btn-examples').click();
  await page.locator('#dialog').getByText('Maze III solution', { exact: true }).click();
}

/** Every problem of the layout as a sentence (an empty list when it is right). */
function layoutProblems(selectors) {
  const problems = [];
  const root = document.documentElement;
  if (root.scrollWidth > root.clientWidth) problems.push(`the page is ${root.scrollWidth}px wide in a ${root.clientWidth}px window`);
  const boxes = [];
  for (const selector of selectors) {
    const el = document.querySelector(selector);
    if (!el) continue; // a part another point adds later (the Lessons button)
    const box = el.getBoundingClientRect();
    if (box.width < 24 || box.height < 12) problems.push(`${selector} is squeezed to ${Math.round(box.width)}×${Math.round(box.height)}`);
    if (box.left < 0 || box.top < 0 || box.right > innerWidth || box.bottom > innerHeight) {
      problems.push(`${selector} is off screen at ${Math.round(box.left)},${Math.round(box.top)}-${Math.round(box.right)},${Math.round(box.bottom)}`);
    }
    if (el.scrollWidth > el.clientWidth + 1) problems.push(`${selector}'s words are cut off (${el.scrollWidth} > ${el.clientWidth})`);
    // Nothing lies over it: the middle of its box is itself (or inside it).
    const hit = document.elementFromPoint(box.left + box.width / 2, box.top + box.height / 2);
    if (!hit || !(el === hit || el.contains(hit))) problems.push(`${selector} is covered by ${hit ? hit.id || hit.className || hit.tagName : 'nothing'}`);
    boxes.push([selector, box]);
  }
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const [a, p] = boxes[i];
      const [b, q] = boxes[j];
      if (p.left < q.right - 1 && q.left < p.right - 1 && p.top < q.bottom - 1 && q.top < p.bottom - 1) problems.push(`${a} overlaps ${b}`);
    }
  }
  return problems;
}


describeInBrowser('small screens in every language', () => {
  const app = useAppHost();

  test('at 1024×768, 1280×720 and 1366×768 nothing overlaps, nothing scrolls sideways, the main actions show', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url);
    const found = [];
    for (const [width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      for (const language of LANGUAGES) {
        await page.locator('#language-select').selectOption(language);
        // Two animation frames: the relabelled, resized page has been laid out and drawn.
        await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        for (const problem of await page.evaluate(layoutProblems, MAIN)) found.push(`${width}×${height} ${language}: ${problem}`);
      }
    }
    expect(found).toEqual([]);
    // The arena picture keeps a useful size in the room left to it.
    expect((await page.locator('#arena-canvas').boundingBox()).height).toBeGreaterThan(200);
    expect(errors).toEqual([]);
    await page.close();
  });

  /** Each zoom, undo or trash control, Blockly's own or the IDE's, that lies over the blocks' drawing area. */
  function zoomControlsOverBlocks() {
    const area = document.getElementById('blocks').getBoundingClientRect();
    return [...document.querySelectorAll('.blocklyZoom, .blocklyTrash, .zoom-bar button')].filter((el) => {
      const box = el.getBoundingClientRect();
      return box.width > 0 && box.left < area.right && area.left < box.right && box.top < area.bottom && area.top < box.bottom;
    }).map((el) => el.id || el.getAttribute('class'));
  }
  const ZOOM = ['#btn-undo', '#btn-redo', '#btn-zoom-out', '#btn-zoom-in', '#btn-zoom-reset', '#btn-add-robot'];

  test('at 1024×768 and 1280×800 the zoom and undo buttons sit over the workspace, not on its blocks (no trash can there), overlap nothing and zoom', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url, { welcome: true, viewport: SCHOOL_LAPTOP });
    await page.getByRole('button', { name: 'Start lesson 1' }).click(); // its program block fills the narrow workspace
    await page.locator('#lesson-panel').waitFor();
    const found = [];
    const look = async (where) => {
      await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
      for (const problem of await page.evaluate(layoutProblems, ZOOM)) found.push(`${where}: ${problem}`);
      for (const control of await page.evaluate(zoomControlsOverBlocks)) found.push(`${where}: ${control} lies over the blocks`);
    };
    await look('lesson 1 at 1024×768');
    await openMazeSolution(page);
    for (const [width, height] of [[1024, 768], [1280, 800]]) {
      await page.setViewportSize({ width, height });
      for (const language of ['en', 'de']) {
        await page.locator('#language-select').selectOption(language);
        await look(`Maze III solution at ${width}×${height} ${language}`);
      }
    }
    expect(found).toEqual([]);
    // They zoom the workspace, and the middle one puts it back as it started.
    const scale = () => page.evaluate(() => window.evobotStudio.editor.workspace.scale);
    const start = await scale();
    await page.locator('#btn-zoom-in').click();
    expect(await scale()).toBeGreaterThan(start);
    await page.locator('#btn-zoom-out').click();
    await page.locator('#btn-zoom-out').click();
    expect(await scale()).toBeLessThan(start);
    await page.locator('#btn-zoom-reset').click();
    expect(await scale()).toBeCloseTo(start, 5);
    await page.locator('#language-select').selectOption('en');
    expect(errors).toEqual([]);
    await page.close();
  });

  test('a block dragged back to the toolbox is deleted, and Undo brings it back (Redo deletes it again)', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url, { viewport: SCHOOL_LAPTOP });
    await openMazeSolution(page);
    const blocks = () => page.evaluate(() => window.evobotStudio.editor.workspace.getAllBlocks(false).length);
    const before = await blocks();
    expect(await page.locator('#btn-undo').isDisabled()).toBe(true); // an opened document has nothing to undo
    // The program's first block, grabbed by its left edge and dropped on the toolbox.
    const grab = await page.evaluate(() => {
      const { editor } = window.evobotStudio;
      const hat = editor.workspace.getTopBlocks(false).find((b) => b.type === 'evobot_program');
      const first = hat.getChildren(true)[0];
      const box = first.getSvgRoot().getBoundingClientRect();
      return { x: box.left + 6, y: box.top + 8, id: first.id };
    });
    const toolbox = await page.locator('.blocklyToolbox').boundingBox();
    await page.mouse.move(grab.x, grab.y);
    await page.mouse.down();
    await page.mouse.move(grab.x + 20, grab.y + 10, { steps: 4 });
    await page.mouse.move(toolbox.x + toolbox.width / 2, toolbox.y + toolbox.height / 2, { steps: 12 });
    await page.mouse.up();
    await page.waitForFunction((id) => !window.evobotStudio.editor.workspace.getBlockById(id), grab.id);
    expect(await blocks()).toBeLessThan(before);
    await page.locator('#btn-undo').click();
    await page.waitForFunction((id) => window.evobotStudio.editor.workspace.getBlockById(id), grab.id);
    expect(await blocks()).toBe(before);
    await page.locator('#btn-redo').click();
    await page.waitForFunction((id) => !window.evobotStudio.editor.workspace.getBlockById(id), grab.id);
    expect(errors).toEqual([]);
    await page.close();
  });

  test('the arena editor fits the dialog at 1024×768, and a straight-line wall drag draws a thin wall', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url, { viewport: SCHOOL_LAPTOP });
    await page.locator('#btn-arena-pick').click();
    await page.getByRole('dialog').getByRole('button', { name: 'Colour arena' }).click();
    await page.getByRole('button', { name: 'Edit arena' }).click();
    const canvas = page.locator('.editor-canvas');
    await canvas.waitFor();
    const fits = await page.evaluate(() => {
      const body = document.querySelector('#dialog .body');
      const box = document.querySelector('.editor-canvas').getBoundingClientRect();
      const frame = body.getBoundingClientRect();
      return { scrolls: body.scrollHeight > body.clientHeight, inside: box.top >= frame.top && box.bottom <= frame.bottom };
    });
    expect(fits).toEqual({ scrolls: false, inside: true });
    // A drag along a straight line, left to right: one thin wall, one grid cell thick.
    const box = await canvas.boundingBox();
    const y = box.y + box.height * 0.3;
    await page.mouse.move(box.x + box.width * 0.3, y);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.7, y, { steps: 6 });
    await page.mouse.up();
    await page.getByRole('button', { name: 'Use this arena' }).click();
    const { walls, cellSize } = await page.evaluate(() => window.evobotStudio.doc.project.arena.custom);
    expect(walls).toHaveLength(1);
    expect(walls[0].h).toBe(cellSize);
    expect(walls[0].w).toBeGreaterThan(cellSize * 5);
    expect(errors).toEqual([]);
    await page.close();
  });

  test('the Evolve and Robot panels fit their place at 1024×768 in every language: no sideways scroll, Close in view', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url, { viewport: SCHOOL_LAPTOP });
    const found = [];
    for (const language of LANGUAGES) {
      await page.locator('#language-select').selectOption(language);
      for (const [button, panel, close] of [['#btn-evolve', '#evolve-panel', '#ev-close'], ['#btn-connect', '#robot-panel', '#rb-close']]) {
        await page.locator(button).click();
        await page.locator(panel).waitFor();
        const problems = await page.evaluate(([panelSelector, closeSelector]) => {
          const root = document.querySelector(panelSelector);
          const box = root.getBoundingClientRect();
          const shut = document.querySelector(closeSelector).getBoundingClientRect();
          return [
            ...(root.scrollWidth > root.clientWidth + 1 ? [`is ${root.scrollWidth}px wide in ${root.clientWidth}px`] : []),
            ...(shut.right > box.right || shut.left < box.left ? ['its Close button is cut off'] : []),
          ];
        }, [panel, close]);
        for (const problem of problems) found.push(`${language} ${panel} ${problem}`);
        await page.keyboard.press('Escape');
      }
    }
    expect(found).toEqual([]);
    expect(errors).toEqual([]);
    await page.close();
  });

  test('a maze solution run at 1024×768 in German and at 1440×900 in English: the goal, counters and legend in view', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url);
    fs.mkdirSync(SCREENSHOTS, { recursive: true });
    for (const [width, height, language, examples, file] of [[1024, 768, 'de', 'Beispiele', 'ide-1024x768-de.png'], [1440, 900, 'en', 'Examples', 'ide-1440x900-en.png']]) {
      await page.setViewportSize({ width, height });
      await page.locator('#language-select').selectOption(language);
      await page.getByRole('button', { name: examples, exact: true }).click();
      await page.getByRole('dialog').waitFor();
      const discard = page.locator('dialog[open] footer .primary');
      if (await page.locator('dialog[open] #dialog-title').textContent() !== examples) await discard.click();
      await page.getByRole('dialog').getByRole('button', { name: /maze3-solution\.txt/ }).click();
      await page.locator('#speed-input').fill('6');
      await page.locator('#btn-run').click();
      await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
      await expect(page.locator('#arena-message').getAttribute('class')).resolves.toMatch(/goal/);
      const inView = await page.evaluate(() => ['#arena-message', '#counters', '#arena-legend', '#btn-evolve'].every((selector) => {
        const box = document.querySelector(selector).getBoundingClientRect();
        return box.height > 0 && box.top >= 0 && box.bottom <= innerHeight && box.right <= innerWidth;
      }));
      expect({ width, inView }).toEqual({ width, inView: true });
      // Its score in the language's numbers: a decimal comma in German.
      await expect(page.locator('#counters [data-counter="cCodelength"] dd').textContent()).resolves.toMatch(language === 'de' ? /^\d+,\d$/ : /^\d+\.\d$/);
      await page.screenshot({ path: path.join(SCREENSHOTS, file) });
    }
    expect(errors).toEqual([]);
    await page.close();
  });
});
