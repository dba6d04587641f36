'use strict';
// The language switch, end to end in Chromium: after switching to German (then French) no
// visible text and no accessible name on the page, in the Examples, Open, arena picker and
// arena editor dialogs, the evolve panel (its expert settings unfolded) or the robot panel is
// still one of our English strings or an English built-in arena title, or the very text the
// same place shows in English (Blockly's own names included). The expert labels and the speed
// slider's spoken value are checked to be this language's words.
const fs = require('fs');
const path = require('path');
const { describeInBrowser, startWebHost, launchBrowser, tempProjectsDir, openApp, ROOT, useAppHost, screenshot } = require('./support/browser');
const { CATALOGUES: APP } = require('../../app/renderer/i18n');
const { WORDS: EVOLVE, expertLabelKey } = require('../../app/renderer/evolve/words');
const { WORDS: ROBOT } = require('../../app/renderer/robot/words');
const { EXPERT_FIELDS } = require('../../app/renderer/evolve/settings');
const { listArenas } = require('../../sim/arenas');
const BLOCKS_EN = require('../../blocks/msg/en.json');

jest.setTimeout(180000);

// Words that are the same in English and the other language (checked below to really be that
// language's translation somewhere in our catalogues, so the list cannot hide a missing one).
const SAME_WORD = {
  de: ['Arena', 'Text', 'Pause', 'Fitness', 'Population', 'Mutation', 'OK', 'Start', 'Name', 'Linux', 'Windows', 'macOS', 'orange', 'cyan', 'magenta'],
  fr: ['Expert', 'Pause', 'Population', 'Mutation', 'Obstacles', 'obstacles', 'Obstacle', 'Fitness', 'fitness', 'OK', 'distance', 'angle', 'Robot', 'robot',
    'Port', 'Variables', 'Linux', 'Windows', 'macOS', 'orange', 'turquoise', 'cyan', 'violet', 'magenta'],
};

// Data, not words: the same in every language (the brand, the languages' own names, file names,
// grammar names, numbers and units, the robot panel's tabs NXT 1 and NXT 2).
const DATA = ['Evobot Studio', 'English', 'Deutsch', 'Français', 'NXC', 'LEGO NXT', 'NXT 1', 'NXT 2', ...fs.readdirSync(path.join(ROOT, 'grammars')).map((f) => f.replace(/\.bnf$/, ''))];
const DATA_PATTERN = /^[^\p{L}]*$|^[\d.,]+ ?(cm|mm|ms|s)$|^[\w-]+\.(txt|evobot|json|bnf)$/u;

const textsOf = (value) => (Array.isArray(value) ? value : [value]).filter((v) => typeof v === 'string');
const catalogueTexts = (catalogue) => Object.values(catalogue).flatMap(textsOf);

/**
 * Every English string of ours, as matchers of a whole shown text: a text with {slots} matches
 * whatever fills them; a block message is shown in pieces around its %1 inputs.
 */
function englishMatchers() {
  const escape = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
  const ours = [APP.en, EVOLVE.en, ROBOT.en].flatMap(catalogueTexts).map((text) => text.trim()).filter(Boolean);
  const blockPieces = catalogueTexts(BLOCKS_EN).flatMap((text) => text.split(/%\d+|%\{BKY_\w+\}/)).map((s) => s.trim()).filter(Boolean);
  const titles = listArenas().map((arena) => arena.title);
  // An ICU plural ({n, plural, one {…} other {…}}) is a slot too; a text that is all slots
  // ('{found}') has no words of its own to look for.
  const slotted = (text) => text.replace(/\{\w+, plural,(?:[^{}]|\{[^{}]*\})*\}/g, '{n}');
  return [...new Set([...ours, ...blockPieces, ...titles])].map(slotted)
    .filter((text) => /\p{L}/u.test(text.replace(/\{\w+\}/g, '')))
    .map((text) => ({
      text,
      pattern: new RegExp(`^${text.split(/\{\w+\}/).map(escape).join('.+')}$`, 's'),
    }));
}

/**
 * In the page: every visible text node and every visible element's accessible text, each with
 * where it is (for people) and its place in the DOM (the same element in another language).
 */
function collectShownTexts(rootSelector) {
  const root = document.querySelector(rootSelector);
  const shown = (el) => el.checkVisibility({ checkOpacity: true, checkVisibilityCSS: true });
  const where = (el) => {
    const holder = el.closest('[id]');
    return `${el.tagName.toLowerCase()}${el.className && typeof el.className === 'string' ? '.' + el.className.split(' ')[0] : ''} in #${holder ? holder.id : '?'}`;
  };
  const place = (el) => (el.id || !el.parentElement ? `#${el.id}` : `${place(el.parentElement)}>${[...el.parentElement.children].indexOf(el)}`);
  const found = [];
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    const el = node.parentElement;
    if (el && shown(el) && node.textContent.trim()) {
      found.push({ text: node.textContent.trim(), where: where(el), place: `${place(el)}/${[...el.childNodes].indexOf(node)}` });
    }
  }
  for (const el of [root, ...root.querySelectorAll('*')]) {
    if (!shown(el)) continue;
    for (const attr of ['aria-label', 'title', 'alt', 'aria-valuetext']) {
      const value = el.getAttribute(attr);
      if (value && value.trim()) found.push({ text: value.trim(), where: `${attr} of ${where(el)}`, place: `${place(el)}@${attr}` });
    }
    if (el.tagName === 'SELECT') {
      [...el.options].forEach((option, i) => found.push({ text: option.textContent.trim(), where: `option of ${where(el)}`, place: `${place(el)}/option${i}` }));
    }
  }
  return found;
}

describeInBrowser('the IDE in German and French', () => {
  const matchers = englishMatchers();
  let host;
  let browser;
  let page;
  let pageErrors;
  let english;

  beforeAll(async () => {
    host = await startWebHost(tempProjectsDir());
    browser = await launchBrowser();
    ({ page, errors: pageErrors } = await openApp(browser, host.url));
    page.setDefaultTimeout(60000); // the whole suite runs beside this one on a slow machine
    english = await visitEverySurface(); // what each place shows in English, to compare with
  });

  afterAll(async () => {
    if (browser) await browser.close();
    if (host) await host.stop();
  });

  /** The shown texts under rootSelector. */
  async function shownUnder(rootSelector) {
    const texts = await page.evaluate(collectShownTexts, rootSelector);
    expect(texts.length).toBeGreaterThan(0);
    return texts;
  }

  /** Opens the page's dialog with `button`, reads it, and closes it with Escape. */
  async function shownInDialog(button) {
    await page.locator(button).click();
    await page.locator('#dialog[open]').waitFor();
    const texts = await shownUnder('#dialog');
    await page.keyboard.press('Escape');
    await page.locator('#dialog:not([open])').waitFor({ state: 'attached' });
    return texts;
  }

  /** Opens a panel, unfolds its folded parts too, reads it, and closes it. */
  async function shownInPanel(button, panelSelector, closeButton) {
    await page.locator(button).click();
    await page.locator(panelSelector).waitFor();
    await page.evaluate((selector) => { for (const d of document.querySelectorAll(`${selector} details`)) d.open = true; }, panelSelector);
    const texts = await shownUnder(panelSelector);
    await page.locator(closeButton).click();
    await page.locator(panelSelector).waitFor({ state: 'hidden' });
    return texts;
  }

  /** The same walk in whatever language is on: the shown texts of every surface. */
  async function visitEverySurface() {
    const shown = { examples: await shownInDialog('#btn-examples') };
    // A program as blocks, run to the end: block labels, counters and the end message are shown.
    await page.locator('#btn-examples').click();
    await page.locator('#dialog').getByRole('button', { name: /maze3-solution\.txt/ }).click();
    await page.locator('#speed-input').fill('6');
    await page.locator('#btn-run').click();
    await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
    await page.evaluate(() => window.evobotStudio.Blockly.renderManagement.finishQueuedRenders()); // blocks drawn
    shown.page = await shownUnder('body');
    shown.arenaPicker = await shownInDialog('#btn-arena-pick');
    shown.arenaEditor = await shownInDialog('#btn-arena-edit');
    shown.openDialog = await shownInDialog('#btn-open');
    shown.evolvePanel = await shownInPanel('#btn-evolve', '#evolve-panel', '#ev-close');
    shown.robotPanel = await shownInPanel('#btn-connect', '#robot-panel', '#rb-close');
    return shown;
  }

  test.each(Object.keys(SAME_WORD))('the same-word list for %s holds only words that language really uses', (language) => {
    const translations = new Set([APP, EVOLVE, ROBOT].flatMap((c) => catalogueTexts(c[language])).concat(
      catalogueTexts(require(`../../blocks/msg/${language}.json`)).flatMap((t) => t.split(/%\d+/)).map((s) => s.trim())));
    expect(SAME_WORD[language].filter((word) => !translations.has(word))).toEqual([]);
  });

  test.each(['de', 'fr'])('in %s nothing shown is English', async (language) => {
    await page.locator('#language-select').selectOption(language);
    await page.waitForFunction((l) => document.documentElement.lang === l, language);
    const shown = await visitEverySurface();
    const allowed = new Set([...SAME_WORD[language], ...DATA]);
    const left = Object.fromEntries(Object.entries(shown).map(([surface, texts]) => {
      const unchanged = new Set(english[surface].map((e) => `${e.place}\n${e.text}`));
      return [surface, texts
        .filter(({ text }) => !allowed.has(text) && !DATA_PATTERN.test(text))
        .filter(({ text, place }) => matchers.some((m) => m.pattern.test(text)) || unchanged.has(`${place}\n${text}`))
        .map(({ text, where }) => `${text} (${where})`)];
    }));
    const all = Object.entries(left).flatMap(([surface, texts]) => texts.map((text) => `${surface}: ${text}`));
    expect(all).toEqual([]);
    // The expert settings were unfolded and read: each field is labelled in this language.
    const expertLabels = shown.evolvePanel.filter(({ where }) => where === 'span in #ev-expert').map(({ text }) => text);
    expect(expertLabels).toEqual(Object.keys(EXPERT_FIELDS).map((field) => EVOLVE[language][expertLabelKey(field)]));
    // The speed slider (left at its last step by the run) is spoken as the shown speed name.
    const spokenSpeed = shown.page.filter(({ where }) => where === 'aria-valuetext of input in #speed-input').map(({ text }) => text);
    expect(spokenSpeed).toEqual([APP[language].speedNames[6]]);
    expect(pageErrors).toEqual([]);
  });

  test('a project not named yet is "untitled" in the language of the moment', async () => {
    await page.locator('#btn-new').click();
    await page.waitForFunction(() => window.evobotStudio.doc.project.program.text === '');
    await page.locator('#language-select').selectOption('de');
    await expect(page.locator('#project-name').textContent()).resolves.toBe(APP.de.untitled);
    await page.locator('#language-select').selectOption('fr');
    await expect(page.locator('#project-name').textContent()).resolves.toBe(APP.fr.untitled);
    expect(pageErrors).toEqual([]);
  });
});

describeInBrowser('a first start in the browser\'s language', () => {
  const app = useAppHost();

  test('a German browser with nothing saved opens in German, the welcome included', async () => {
    const page = await app.browser.newPage({ viewport: { width: 1024, height: 768 }, locale: 'de-DE', welcome: true });
    try {
      await page.goto(app.host.url, { timeout: 30000 });
      await page.waitForFunction(() => window.evobotStudio && document.querySelector('dialog').open);
      expect(await page.evaluate(() => [document.documentElement.lang, document.getElementById('language-select').value])).toEqual(['de', 'de']);
      expect(await page.locator('#dialog-title').textContent()).toBe(APP.de['lessons.welcomeTitle']);
      await screenshot(page, 'first-start-german-browser');
    } finally {
      await page.close();
    }
  });
});
