'use strict';
// index.html names every element in the markup itself: each accessible name follows a message
// (no table in main.js adds markers later), so a language switch renames them all.
const fs = require('fs');
const path = require('path');
const { CATALOGUES } = require('../../../app/renderer/i18n');
const { WORDS } = require('../../../app/renderer/evolve/words');

beforeAll(() => {
  const html = fs.readFileSync(path.join(__dirname, '../../../app/renderer/index.html'), 'utf8');
  document.documentElement.innerHTML = html.replace(/<script[\s\S]*?<\/script>/g, '');
});

test('every aria-label in index.html is marked with a message that exists', () => {
  const named = [...document.querySelectorAll('[aria-label]')];
  expect(named.length).toBeGreaterThan(10);
  const unmarked = named.filter((el) => !el.dataset.i18nAria && !el.dataset.evI18nAria).map((el) => el.outerHTML.slice(0, 80));
  expect(unmarked).toEqual([]);
  for (const el of named) {
    if (el.dataset.i18nAria) expect(CATALOGUES.en).toHaveProperty([el.dataset.i18nAria]);
    else expect(WORDS.en).toHaveProperty([el.dataset.evI18nAria]);
  }
});

test('the markers rename the page in German', () => {
  const { createI18n } = require('../../../app/renderer/i18n');
  createI18n('de').apply(document);
  expect(document.querySelector('#btn-connect').getAttribute('aria-label')).toBe(CATALOGUES.de.connectName);
  expect(document.querySelector('.run-controls').getAttribute('aria-label')).toBe(CATALOGUES.de.runControls);
  expect(document.querySelector('#counters').getAttribute('aria-label')).toBe(CATALOGUES.de.countersName);
});
