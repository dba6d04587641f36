'use strict';
// What the classroom re-walk after issue 12 found, in Chromium against `npm run web`: the text
// view never shows a made-up program while the page starts, the title follows an evolved
// program opened from the gallery (an example's name no longer labels evolution's program), the
// evolve panel's replay shows the whole arena, a title the app gave follows the UI language, a
// thesis example says its colours by name to beginners, and so does the robot panel's calibration.
// The first test loads the page twice (what a start shows is its point); the others walk on one
// page, each from where the last left it, as a child's session goes on: a page load is most of
// what a test here costs, and one evolved gallery serves every card they open.
const { describeInBrowser, useAppHost, openApp } = require('./support/browser');

jest.setTimeout(150000);

describeInBrowser('classroom polish', () => {
  const app = useAppHost();

  test('from the first frame the text view shows the real program or nothing, never a placeholder program', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url);
    // A program of the child's own, autosaved, so the next start recovers it.
    await page.evaluate(() => {
      const { doc, loadProject, session, snapshot } = window.evobotStudio;
      loadProject({ ...doc.project, program: { text: 'repeat 3 [ left ]\n', workspace: null } });
      session.edited(snapshot());
      return session.flushAutosave();
    });
    const real = await page.locator('#code-text').inputValue();
    expect(real).toBe('repeat 3 [ left ]\n');
    await page.close();

    const context = await app.browser.newContext({ viewport: { width: 1280, height: 800 } });
    // Every text the text view shows, frame by frame, from the moment it exists.
    await context.addInitScript(() => {
      window.shownTexts = [];
      const watch = () => {
        const box = document.getElementById('code-text');
        if (box) {
          const shown = box.value || box.placeholder;
          if (window.shownTexts[window.shownTexts.length - 1] !== shown) window.shownTexts.push(shown);
        }
        requestAnimationFrame(watch);
      };
      document.addEventListener('DOMContentLoaded', watch);
    });
    const next = await context.newPage();
    await next.goto(app.host.url, { timeout: 30000 });
    await next.waitForFunction((text) => document.getElementById('code-text').value === text, real, { timeout: 30000 });
    await next.evaluate(() => new Promise((resolve) => requestAnimationFrame(resolve)));
    const shown = await next.evaluate(() => window.shownTexts);
    expect(shown.filter((text) => text !== '' && text !== real)).toEqual([]);
    // A blank program is an empty text view, with no example program greyed into it.
    await next.evaluate(() => window.evobotStudio.loadProject({ ...window.evobotStudio.doc.project, program: { text: '', workspace: null } }));
    expect(await next.locator('#code-text').evaluate((box) => [box.value, box.placeholder])).toEqual(['', '']);
    await context.close();
    expect(errors).toEqual([]);
  });

  let shared = null;
  /** The page tests 2 to 5 share, opened by the first of them that runs. */
  async function sharedApp() {
    if (!shared) {
      shared = await openApp(app.browser, app.host.url);
      shared.page.setDefaultTimeout(60000);
    }
    return shared;
  }

  /**
   * Opens the evolve panel's best card as blocks, first evolving a tiny "do something
   * interesting" gallery when the panel has none yet (opening a card is what the titles follow).
   */
  async function openEvolvedCard(page, beforeOpening = async () => {}) {
    await page.locator('#btn-evolve').click();
    if (!(await page.evaluate(() => Boolean(window.evobotStudio.evolvePanel.state.gallery)))) {
      await page.locator('input[name="ev-goal"][value="interesting"]').check();
      const details = page.locator('#ev-expert');
      if (!(await details.evaluate((d) => d.open))) await details.locator('summary').click();
      for (const [field, value] of [['generations', 1], ['population', 8], ['seed', 3]]) await page.locator(`#ev-${field}`).fill(String(value));
      await page.locator('#ev-go').click();
      await page.waitForFunction(() => { const { state } = window.evobotStudio.evolvePanel; return state.gallery && !state.running; });
    }
    await beforeOpening();
    await page.locator('#ev-top .ev-card').first().locator('.ev-open').click();
  }
  /** How much of the panel's replay picture its stage cuts off, in px (top, bottom). */
  const replayCutOff = (page) => page.evaluate(() => {
    const picture = document.getElementById('ev-arena').getBoundingClientRect();
    const stage = document.querySelector('.ev-stage').getBoundingClientRect();
    return { top: Math.max(0, Math.round(stage.top - picture.top)), bottom: Math.max(0, Math.round(picture.bottom - stage.bottom)), height: Math.round(picture.height) };
  });
  const titles = (page) => page.evaluate(() => ({ page: document.title, header: document.getElementById('project-name').textContent, dirty: !document.getElementById('dirty-mark').hidden }));

  test('an evolved program opened over an example is titled as evolution\'s, marked unsaved; a saved file keeps its name', async () => {
    const { page, errors } = await sharedApp();
    const dirty = await page.evaluate(() => window.evobotStudio.session.state.dirty); // the work an earlier test left
    await page.locator('#btn-examples').click();
    if (dirty) await page.getByRole('button', { name: 'Continue without saving' }).click();
    await page.locator('#dialog').getByText('Maze III solution', { exact: true }).click();
    await page.waitForFunction(() => document.title === 'Maze III solution – Evobot Studio');
    // The panel's replay shows the whole arena (its stage once squeezed it to a 120-px strip).
    await openEvolvedCard(page, async () => expect(await replayCutOff(page)).toEqual({ top: 0, bottom: 0, height: expect.any(Number) }));
    expect(await titles(page)).toEqual({ page: '● Found by evolution (Colour arena) – Evobot Studio', header: 'Found by evolution (Colour arena)', dirty: true });
    // Save offers that name, not the example's.
    await page.locator('#btn-save-as').click();
    await expect(page.locator('#dialog-input').inputValue()).resolves.toBe('Found by evolution (Colour arena)');
    await page.locator('#dialog-input').fill('my robot');
    await page.locator('#dialog-input').press('Enter');
    await page.waitForFunction(() => window.evobotStudio.session.state.fileName === 'my robot.evobot' && !window.evobotStudio.session.state.dirty);
    expect(await titles(page)).toEqual({ page: 'my robot – Evobot Studio', header: 'my robot', dirty: false });

    // The file the child named stays theirs: another card opened into it keeps the name, unsaved.
    await openEvolvedCard(page);
    expect(await titles(page)).toEqual({ page: '● my robot – Evobot Studio', header: 'my robot', dirty: true });

    // In German the title is German.
    await page.locator('#btn-new').click();
    await page.getByRole('button', { name: 'Continue without saving' }).click();
    await page.locator('#language-select').selectOption('de');
    // The progress chart, drawn again as the panel opens, writes its numbers as German does (21,6k,
    // not 21.6k): a codelength search's history of two generations, put in for the drawing.
    const ticks = await page.evaluate(() => {
      const { history } = window.evobotStudio.evolvePanel.state;
      const kept = history.splice(0, history.length, { best: 20400, mean: 20400 }, { best: 21644.4, mean: 20800 });
      const texts = [];
      const fill = CanvasRenderingContext2D.prototype.fillText;
      CanvasRenderingContext2D.prototype.fillText = function keep(text, ...at) {
        if (this.canvas.id === 'ev-chart' && /\d/.test(text)) texts.push(text);
        return fill.call(this, text, ...at);
      };
      document.getElementById('btn-evolve').click();
      CanvasRenderingContext2D.prototype.fillText = fill;
      history.splice(0, history.length, ...kept);
      return texts;
    });
    expect(ticks).toEqual(['21,6k', '20,4k']);
    await page.locator('#ev-close').click();
    await openEvolvedCard(page);
    expect(await titles(page)).toEqual({ page: '● Von der Evolution gefunden (Farbenarena) – Evobot Studio', header: 'Von der Evolution gefunden (Farbenarena)', dirty: true });
    expect(errors).toEqual([]);
  });

  test('a name the app gave (an example\'s, a lesson\'s, evolution\'s) follows a language switch; a name the user chose stays', async () => {
    const { page, errors } = await sharedApp();
    const header = () => page.locator('#project-name').textContent();
    const language = (code) => page.locator('#language-select').selectOption(code);
    await language('en'); // the last test left the page in German
    const dirty = await page.evaluate(() => window.evobotStudio.session.state.dirty);
    await page.locator('#btn-examples').click();
    if (dirty) await page.getByRole('button', { name: 'Continue without saving' }).click();
    await page.locator('#dialog').getByText('Maze III solution', { exact: true }).click();
    await language('de');
    expect(await header()).toBe('Lösung für Labyrinth III');
    await language('fr');
    expect(await header()).toBe('Solution du labyrinthe III');
    await language('en');
    await page.evaluate(() => window.evobotStudio.lessons.startLesson(window.evobotStudio.lessons.lessons[0]));
    await page.waitForFunction(() => document.getElementById('project-name').textContent === '1. First moves');
    await language('de');
    expect(await header()).toBe('1. Erste Schritte');
    await page.locator('#ls-close').click(); // close the lesson: Open as blocks names the document again
    await openEvolvedCard(page);
    await language('fr');
    expect(await header()).toBe("Trouvé par l'évolution (Arène des couleurs)");
    // Saved under a name of one's own, it keeps that name in every language.
    await page.locator('#btn-save-as').click();
    await page.locator('#dialog-input').fill('Mon robot');
    await page.locator('#dialog-input').press('Enter');
    await page.waitForFunction(() => window.evobotStudio.session.state.fileName === 'Mon robot.evobot');
    await language('en');
    expect(await header()).toBe('Mon robot');
    expect(errors).toEqual([]);
  });

  test('a thesis example opened at the beginner level says its colours by name, and runs as at the expert level, numbers and all', async () => {
    const { page, errors } = await sharedApp();
    await page.locator('#language-select').selectOption('en');
    /** Opens listing 5.7 (colour-ahead? 5 … 55) at a level, runs it; what its colour slots hold and how the run ended. */
    async function openListing(level) {
      await page.locator('#level-select').selectOption(level);
      const dirty = await page.evaluate(() => window.evobotStudio.session.state.dirty);
      await page.locator('#btn-examples').click();
      if (dirty) await page.getByRole('button', { name: 'Continue without saving' }).click();
      await page.locator('#dialog').getByText('Colour arena behaviour, listing 5.7', { exact: true }).click();
      await page.locator('#speed-input').fill('6');
      await page.locator('#btn-run').click();
      await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
      return page.evaluate(() => ({
        slots: window.evobotStudio.editor.workspace.getAllBlocks(true).filter((b) => b.type === 'evobot_colour_ahead')
          .map((b) => { const input = b.getInputTargetBlock('COLOUR'); return `${input.type} ${input.getFieldValue('COLOUR') ?? input.getFieldValue('NUM')}`; }),
        text: document.getElementById('code-text').value,
        result: window.evobotStudio.runControls.player.episode.result,
      }));
    }
    const beginner = await openListing('beginner');
    expect(beginner.slots).toEqual(['evobot_colour_pick grey', 'evobot_colour_pick green']);
    expect(beginner.text).toMatch(/colour-ahead\? grey .*\n.*colour-ahead\? green /);
    const expert = await openListing('expert');
    expect(expert.slots).toEqual(['math_number 5', 'math_number 55']);
    expect(beginner.result).toEqual(expert.result);
    expect(errors).toEqual([]);
  });

  test('the robot panel\'s calibration shows no colour numbers at the beginner level, and shows them at the expert level', async () => {
    const { page, errors } = await sharedApp();
    await page.locator('#language-select').selectOption('en');
    await page.locator('#level-select').selectOption('beginner');
    await page.locator('#btn-connect').click();
    await page.locator('input[name="rb-how"][value="emulated"]').check();
    await page.locator('#rb-connect').click();
    await page.waitForFunction(() => !document.getElementById('rb-cal-check').disabled);
    // On a school laptop in German each monitor's value is on one line ("0° / 0°" beside the wheels' longer label).
    await page.locator('#language-select').selectOption('de');
    await page.setViewportSize({ width: 1024, height: 768 });
    await page.waitForFunction(() => document.querySelector('#rb-monitor-list [data-monitor="tacho"] dd').textContent.includes('°'));
    const wrapped = await page.locator('#rb-monitor-list dd').evaluateAll((dds) => dds.filter((dd) => {
      const range = document.createRange();
      range.selectNodeContents(dd);
      return new Set([...range.getClientRects()].map((r) => Math.round(r.top))).size > 1;
    }).map((dd) => dd.textContent));
    expect(wrapped).toEqual([]);
    await page.setViewportSize({ width: 1400, height: 900 });
    await page.locator('#language-select').selectOption('en');
    const wizard = async () => {
      await page.locator('#rb-cal-words').evaluate((words) => { words.textContent = ''; });
      await page.locator('#rb-cal-check').click();
      await page.waitForFunction(() => document.getElementById('rb-cal-words').textContent !== '');
      return page.evaluate(() => ({
        fields: [...document.querySelectorAll('#robot-panel .rb-cal label.field')].filter((l) => l.offsetParent !== null).map((l) => l.textContent).join(' | '),
        says: document.getElementById('rb-cal-message').textContent,
        swatch: !document.getElementById('rb-cal-swatch').hidden,
      }));
    };
    const beginner = await wizard();
    expect(beginner.fields).not.toMatch(/NetLogo|RGB/); // neither the rule, nor its threshold or tolerance
    expect(beginner.says).toMatch(/^The sensor sees [a-z ]+\.$/);
    expect(beginner.swatch).toBe(true);
    await page.locator('#level-select').selectOption('expert');
    const expert = await wizard();
    expect(expert.fields).toMatch(/NetLogo/);
    expect(expert.fields).toMatch(/Tolerance \(RGB\)/);
    expect(expert.says).toMatch(/^The sensor sees [a-z ]+ \(\d+, \d+, \d+\)\.$/);
    // What it said is said again in the language switched to, not left in the one before.
    await page.locator('#language-select').selectOption('de');
    await expect(page.locator('#rb-cal-words').textContent()).resolves.toMatch(/^Der Sensor sieht [a-zäöüß ]+ \(\d+, \d+, \d+\)\.$/);
    await page.locator('#language-select').selectOption('en');
    expect(errors).toEqual([]);
  });
});
