'use strict';
// The blocks in a real Chromium: injected with injectOptions and setupWorkspace, offline
// (every request is answered from this repository; any other is a failure), dynamic
// categories filled, language switched on a live workspace.
const fs = require('fs');
const path = require('path');
const esbuild = require('esbuild');
const { describeInBrowser, launchBrowser, ROOT } = require('../e2e/support/browser');

const ORIGIN = 'http://blocks.test/';
const MEDIA = path.join(ROOT, 'node_modules/blockly/media');
const PROGRAM = 'to avoid :angle\n  right :angle\nend\nset speed 2\nifelse obstacle-ahead? [avoid 45] [forward]\n';

const ENTRY = `
const Blockly = require('blockly');
const blocks = require('./blocks');
const { textToWorkspace } = require('./blocks/code-view');
window.start = (program) => {
  blocks.setLocale(Blockly, 'de');
  blocks.defineBlocks(Blockly);
  const workspace = Blockly.inject(document.getElementById('blocks'), blocks.injectOptions({ locale: 'de', level: 'expert', media: 'media/' }));
  blocks.setupWorkspace(Blockly, workspace);
  Blockly.serialization.workspaces.load(textToWorkspace(program), workspace);
  window.Blockly = Blockly;
  window.blocks = blocks;
  window.workspace = workspace;
};
window.flyoutOf = (position) => {
  const toolbox = window.workspace.getToolbox();
  toolbox.selectItemByPosition(position);
  return toolbox.getFlyout().getWorkspace().getTopBlocks(true).map((b) => b.type + ':' + b.toString());
};
window.loadText = (text) => Blockly.serialization.workspaces.load(textToWorkspace(text), window.workspace);
// The centre of a turn block's angle field on the page, and the field's value.
window.angleField = (turnType) => {
  const turn = window.workspace.getAllBlocks(false).find((b) => b.type === turnType);
  const field = turn.getInputTargetBlock('ANGLE').getField('ANGLE');
  const box = field.getSvgRoot().getBoundingClientRect();
  return { x: box.left + box.width / 2, y: box.top + box.height / 2, value: field.getValue() };
};
window.categoryNames = () => window.workspace.getToolbox().getToolboxItems().map((item) => item.getName());
`;

describeInBrowser('blocks in Chromium', () => {
  let browser;
  let page;
  const problems = [];

  beforeAll(async () => {
    const bundle = await esbuild.build({
      stdin: { contents: ENTRY, resolveDir: ROOT, sourcefile: 'blocks-entry.js' },
      bundle: true, platform: 'browser', write: false, logLevel: 'silent',
    });
    const files = {
      '': ['text/html', '<!doctype html><div id="blocks" style="width:1000px;height:700px"></div><script src="bundle.js"></script>'],
      'bundle.js': ['text/javascript', bundle.outputFiles[0].text],
    };
    browser = await launchBrowser();
    page = await browser.newPage({ viewport: { width: 1000, height: 700 } });
    page.on('pageerror', (err) => problems.push(err.message));
    page.on('console', (msg) => { if (msg.type() === 'error') problems.push(msg.text()); });
    await page.route('**/*', (route) => {
      const url = route.request().url();
      if (url.startsWith('data:')) return route.continue();
      const name = url.startsWith(ORIGIN) ? url.slice(ORIGIN.length) : null;
      if (name !== null && files[name]) return route.fulfill({ contentType: files[name][0], body: files[name][1] });
      if (name !== null && name.startsWith('media/') && fs.existsSync(path.join(MEDIA, name.slice(6)))) {
        return route.fulfill({ body: fs.readFileSync(path.join(MEDIA, name.slice(6))) });
      }
      problems.push(`request outside the app: ${url}`);
      return route.abort();
    });
    await page.goto(ORIGIN);
    await page.evaluate((program) => window.start(program), PROGRAM);
  }, 60000);

  afterAll(async () => {
    if (browser) await browser.close();
  });

  test('the program opens as blocks, with no request leaving the app and no error', async () => {
    const types = await page.evaluate(() => window.workspace.getAllBlocks(false).map((b) => b.type));
    expect(types).toEqual(expect.arrayContaining(['evobot_program', 'evobot_ifelse', 'procedures_defnoreturn', 'procedures_callnoreturn']));
    expect(problems).toEqual([]);
  });

  test('screen readers hear each block\'s words, never "empty"', async () => {
    const labels = await page.evaluate(() => [...document.querySelectorAll('.blocklyWorkspace [role="figure"][aria-label]')]
      .map((element) => element.getAttribute('aria-label')));
    expect(labels.length).toBeGreaterThan(5);
    expect(labels.filter((label) => /(^|, )(leer|empty)(,|$)/i.test(label))).toEqual([]);
    expect(labels.some((label) => label.includes('Hindernis vorn?'))).toBe(true);
  });

  test('the variables and procedures categories list the workspace\'s own', async () => {
    // the program block is already on the workspace, so the toolbox offers no second one
    const control = await page.evaluate(() => {
      window.flyoutOf(3);
      const hat = window.workspace.getToolbox().getFlyout().getWorkspace().getTopBlocks(true).find((b) => b.type === 'evobot_program');
      return hat.isEnabled();
    });
    expect(control).toBe(false);
    const names = await page.evaluate(() => window.categoryNames());
    expect(names).toEqual(['Bewegung', 'Fühlen', 'Klang', 'Steuerung', 'Zahlen und Logik', 'Variablen', 'Meine Blöcke']);
    // every static category's blocks render in its flyout
    for (let position = 0; position < 5; position++) {
      expect((await page.evaluate((p) => window.flyoutOf(p), position)).length).toBeGreaterThan(0);
    }
    const variables = await page.evaluate(() => window.flyoutOf(5));
    expect(variables.filter((b) => b.startsWith('variables_get:'))).toEqual(['variables_get:angle', 'variables_get:speed']);
    expect(variables.some((b) => b.startsWith('variables_set:'))).toBe(true);
    const procedures = await page.evaluate(() => window.flyoutOf(6));
    expect(procedures.map((b) => b.split(':')[0])).toEqual(['procedures_defnoreturn', 'procedures_callnoreturn']);
    expect(procedures[1]).toContain('avoid');
    expect(problems).toEqual([]);
  });

  test('the angle opens a dial that turns the way the block turns', async () => {
    await page.evaluate(() => window.loadText('right 30\nleft 30'));
    for (const [type, expected] of [['evobot_right_by', 90], ['evobot_left_by', 270]]) {
      const field = await page.evaluate((t) => window.angleField(t), type);
      expect(field.value).toBe(30);
      await page.mouse.click(field.x, field.y);
      const dial = await page.waitForSelector('.blocklyDropDownDiv svg.evobotAngleDial', { state: 'visible' });
      await page.waitForTimeout(400); // the drop-down slides into place
      const box = await dial.boundingBox();
      // The dial's right-hand edge: a quarter turn clockwise from straight ahead.
      await page.mouse.click(box.x + box.width * 0.9, box.y + box.height / 2);
      expect(await page.evaluate((t) => window.angleField(t).value, type)).toBe(expected);
      await page.keyboard.press('Enter');
    }
    expect(problems).toEqual([]);
  });

  test('toolbox search opens a results category; workspace search selects the matching block', async () => {
    await page.evaluate((program) => window.loadText(program), PROGRAM);
    const found = await page.evaluate(() => {
      window.blocks.searchToolbox(window.workspace, 'links', { level: 'expert', locale: 'de' });
      const toolbox = window.workspace.getToolbox();
      return { first: window.categoryNames()[0], flyout: toolbox.getFlyout().getWorkspace().getTopBlocks(true).map((b) => b.type) };
    });
    expect(found).toEqual({ first: 'Suchergebnisse', flyout: ['evobot_left', 'evobot_left_by'] });
    expect(await page.evaluate(() => {
      window.blocks.searchToolbox(window.workspace, '', { level: 'expert', locale: 'de' });
      return window.categoryNames()[0];
    })).toBe('Bewegung');
    const selected = await page.evaluate(() => {
      const ids = window.blocks.searchWorkspace(window.Blockly, window.workspace, 'Hindernis', { locale: 'de' });
      return { ids: ids.length, type: window.Blockly.common.getSelected().type };
    });
    expect(selected).toEqual({ ids: 1, type: 'evobot_obstacle_ahead' });
    expect(problems).toEqual([]);
  });

  test('switching language relabels the blocks and the toolbox', async () => {
    await page.evaluate((program) => window.loadText(program), PROGRAM);
    const before = await page.evaluate(() => window.workspace.getAllBlocks(true).map((b) => b.toString()).join(' | '));
    expect(before).toContain('Hindernis vorn?');
    await page.evaluate(() => window.blocks.switchLanguage(window.Blockly, window.workspace, 'fr', { level: 'expert' }));
    const after = await page.evaluate(() => window.workspace.getAllBlocks(true).map((b) => b.toString()).join(' | '));
    expect(after).toContain('obstacle devant ?');
    expect(await page.evaluate(() => window.categoryNames()[0])).toBe('Mouvement');
    expect(problems).toEqual([]);
  });
});
