'use strict';
// The Electron menu as a pure function: every command reaches the renderer, and its words are
// the UI language's (the renderer says its language through the host call app.language).
const { menuTemplate, MENU_LANGUAGES, MENU_WORDS } = require('../../app/menu-template');
const { LANGUAGES } = require('../../app/renderer/i18n');
const { UI_LANGUAGES } = require('../../app/host/validate');

const labelsOf = (template) => template.flatMap((menu) => [menu.label, ...(menu.submenu || []).map((entry) => entry.label)]).filter(Boolean);

test('the menu, the host and the renderer know the same languages, and each menu language has every word', () => {
  expect(MENU_LANGUAGES).toEqual(LANGUAGES);
  expect(UI_LANGUAGES).toEqual(LANGUAGES);
  for (const language of MENU_LANGUAGES) expect(Object.keys(MENU_WORDS[language]).sort()).toEqual(Object.keys(MENU_WORDS.en).sort());
});

test('every menu item sends its command, in every language and on every platform', () => {
  for (const platform of ['linux', 'win32', 'darwin']) {
    for (const language of MENU_LANGUAGES) {
      const sent = [];
      const template = menuTemplate((command) => sent.push(command), platform, language);
      for (const entry of template.flatMap((menu) => menu.submenu || [])) if (entry.click) entry.click();
      expect(sent).toEqual(['new', 'open', 'examples', 'save', 'save-as', 'export-png', 'run', 'step', 'stop', 'reset']);
    }
  }
});

test.each(['de', 'fr'])('in %s every label (roles too) is that language\'s word, none left English', (language) => {
  const english = labelsOf(menuTemplate(() => {}, 'linux', 'en'));
  const translated = labelsOf(menuTemplate(() => {}, 'linux', language));
  expect(translated).toHaveLength(english.length);
  expect(english.length).toBeGreaterThan(20);
  expect(translated).toEqual(expect.arrayContaining(Object.values(MENU_WORDS[language]).filter((word) => word !== MENU_WORDS[language].close)));
  translated.forEach((label, i) => expect([label, english[i]]).not.toEqual([english[i], english[i]]));
  // Roles keep what they do and take the language's label.
  const edit = menuTemplate(() => {}, 'linux', language).find((menu) => menu.label === MENU_WORDS[language].edit);
  expect(edit.submenu.find((entry) => entry.role === 'undo').label).toBe(MENU_WORDS[language].undo);
});

test('macOS gets its app menu and Close; an unknown language is English', () => {
  const mac = menuTemplate(() => {}, 'darwin', 'de');
  expect(mac[0]).toEqual({ role: 'appMenu' });
  expect(mac[1].submenu.find((entry) => entry.role === 'close').label).toBe(MENU_WORDS.de.close);
  expect(labelsOf(menuTemplate(() => {}, 'linux', 'xx'))).toEqual(labelsOf(menuTemplate(() => {}, 'linux')));
});
