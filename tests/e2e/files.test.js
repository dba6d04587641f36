'use strict';
// Files in and out of the browser version (issue 12, points 11 and 12): projects opened from this
// computer (picked or dropped) and downloaded to it, and results as CSV for a spreadsheet from the
// gallery and from the CLI.
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { describeInBrowser, useAppHost, openApp, ROOT } = require('./support/browser');

jest.setTimeout(120000);


/** A CSV text as rows of fields (quotes and commas inside quotes kept). */
function parseCsv(text) {
  const rows = [];
  let row = [];
  let field = '';
  let quoted = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (quoted) {
      if (c === '"' && text[i + 1] === '"') { field += '"'; i++; } else if (c === '"') quoted = false; else field += c;
    } else if (c === '"') quoted = true;
    else if (c === ',') { row.push(field); field = ''; } else if (c === '\n') { row.push(field); rows.push(row); row = []; field = ''; } else field += c;
  }
  return rows;
}

/** Rows as objects keyed by the header. */
function records(text) {
  const [header, ...rows] = parseCsv(text);
  return rows.map((r) => Object.fromEntries(header.map((name, i) => [name, r[i]])));
}

async function downloadText(page, button) {
  const [download] = await Promise.all([page.waitForEvent('download'), button.click()]);
  return { name: download.suggestedFilename(), text: fs.readFileSync(await download.path(), 'utf8') };
}

async function setExpert(page, values) {
  const details = page.locator('#ev-expert');
  if (!(await details.evaluate((d) => d.open))) await details.locator('summary').click();
  for (const [key, value] of Object.entries(values)) await page.locator(`#ev-${key}`).fill(String(value));
}

describeInBrowser('files in and out', () => {
  const app = useAppHost();

  test('the gallery saves the evolution history and the explore results as CSV, like `evobot evolve --csv`', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url);
    page.setDefaultTimeout(60000);
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await page.getByText('Do something interesting').click();
    await setExpert(page, { runs: 2, generations: 2, population: 6, seed: 1 });
    await page.locator('#ev-go').click();
    await page.waitForFunction(() => !window.evobotStudio.evolvePanel.state.running && window.evobotStudio.evolvePanel.state.result);
    const history = await downloadText(page, page.getByRole('button', { name: 'Save results (CSV)' }));
    expect(history.name).toMatch(/\.csv$/);
    const rows = records(history.text);
    // One row per run × generation (generation 0 is the first population), the settings in columns.
    expect(rows.map((r) => `${r.run}:${r.generation}`)).toEqual(['1:0', '1:1', '1:2', '2:0', '2:1', '2:2']);
    for (const r of rows) {
      expect(r).toMatchObject({ population: '6', generations: '2', runs: '2', seed: '1', fitness: 'codelength', arenas: 'colour' });
      expect(Number(r.best)).toBeGreaterThanOrEqual(Number(r.mean));
      expect(Number.isInteger(Number(r.invalid))).toBe(true);
    }

    await page.locator('#ev-mode-explore').click();
    await page.locator('#ev-samples').fill('12');
    await page.locator('#ev-go').click();
    await page.waitForFunction(() => !window.evobotStudio.evolvePanel.state.running && window.evobotStudio.evolvePanel.state.job.kind === 'explore'
      && window.evobotStudio.evolvePanel.state.result);
    const explored = records((await downloadText(page, page.getByRole('button', { name: 'Save results (CSV)' }))).text);
    expect(explored.length).toBeGreaterThan(0);
    expect(explored[0]).toMatchObject({ list: 'top', rank: '1', samples: '12', fitness: 'codelength' });
    expect(explored[0].program.length).toBeGreaterThan(0);
    expect(errors).toEqual([]);
    await page.close();

    // The CLI writes the same table.
    const csv = path.join(app.projectsDir, 'history.csv');
    execFileSync(process.execPath, [path.join(ROOT, 'bin', 'evobot.js'), 'evolve', '--grammar', 'maze', '--arena', 'maze1', '--fitness', 'maze',
      '--runs', '2', '--generations', '1', '--population', '6', '--csv', csv, '--json'], { encoding: 'utf8' });
    const cli = records(fs.readFileSync(csv, 'utf8'));
    expect(cli.map((r) => `${r.run}:${r.generation}`)).toEqual(['1:0', '1:1', '2:0', '2:1']);
    expect(Object.keys(cli[0]).slice(0, 5)).toEqual(['run', 'generation', 'best', 'mean', 'invalid']);
    expect(cli[0]).toMatchObject({ population: '6', fitness: 'maze', arenas: 'maze1', grammar: 'maze' });
  });

  test('opens a project from this computer (picked or dropped) and downloads projects, arenas and the NXC', async () => {
    const { page, errors } = await openApp(app.browser, app.host.url);
    const project = (title, text) => JSON.stringify({ format: 'evobot-project', version: 1, title, program: { text, workspace: null }, arena: { name: 'maze2', custom: null } });
    await page.getByRole('button', { name: 'Open…' }).click();
    await page.getByRole('dialog').waitFor();
    const discard = page.getByRole('button', { name: 'Continue without saving' }); // the search above left edits
    if (await discard.count()) await discard.click();
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Open from this computer…' }).click()]);
    await chooser.setFiles({ name: 'homework.evobot', mimeType: 'application/json', buffer: Buffer.from(project('Homework', 'forward\nright\n')) });
    await page.waitForFunction(() => document.getElementById('project-name').textContent === 'Homework');
    expect(await page.locator('#code-text').inputValue()).toBe('forward\nright\n');
    // Not bound to a file of the projects folder: Save will ask for a name.
    expect(await page.evaluate(() => window.evobotStudio.session.state.fileName)).toBe(null);

    // Dropped on the window.
    await page.evaluate((text) => {
      const transfer = new DataTransfer();
      transfer.items.add(new File([text], 'dropped.evobot', { type: 'application/json' }));
      window.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    }, project('Dropped', 'left\n'));
    await page.waitForFunction(() => document.querySelector('dialog[open]') || document.getElementById('project-name').textContent === 'Dropped');
    if (await discard.count()) await discard.click();
    await page.waitForFunction(() => document.getElementById('project-name').textContent === 'Dropped');
    expect(await page.evaluate(() => window.evobotStudio.doc.project.arena.name)).toBe('maze2');

    // Save as… offers the download: the same project file.
    await page.getByRole('button', { name: 'Save as…' }).click();
    await page.getByRole('textbox', { name: 'Project name' }).fill('For home');
    const downloaded = await downloadText(page, page.getByRole('button', { name: 'Download to this computer' }));
    expect(downloaded.name).toBe('For home.evobot');
    expect(JSON.parse(downloaded.text)).toMatchObject({ format: 'evobot-project', title: 'For home', program: { text: 'left\n' }, arena: { name: 'maze2' } });
    // The arena and the robot code download too.
    expect((await downloadText(page, page.getByRole('button', { name: 'Export arena' }))).name).toBe('maze2.json');
    await page.getByRole('tab', { name: 'NXC (robot code)' }).click();
    const nxc = await downloadText(page, page.getByRole('button', { name: 'Save .nxc' }));
    expect(nxc.text).toMatch(/task main/);
    expect(errors).toEqual([]);
    await page.close();
  });
});
