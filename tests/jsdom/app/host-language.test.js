/**
 * @jest-environment node
 */
'use strict';
// app.language: the renderer tells the host its UI language (Electron rewords its menu with it).
const os = require('os');
const { createHandlers, dispatch } = require('../../../app/host/handlers');
const { createProjectStore } = require('../../../app/host/project-store');

function handlersTelling(onLanguage) {
  return createHandlers({ store: createProjectStore(os.tmpdir()), examplesDir: os.tmpdir(), shell: 'electron', version: '0', onLanguage });
}

test('a known language reaches the shell', async () => {
  const heard = [];
  const handlers = handlersTelling((language) => heard.push(language));
  await expect(dispatch(handlers, 'app.language', { language: 'fr' })).resolves.toEqual({ language: 'fr' });
  await dispatch(handlers, 'app.language', { language: 'de' });
  expect(heard).toEqual(['fr', 'de']);
});

test('anything else is refused with what was expected, and the shell hears nothing', async () => {
  const heard = [];
  const handlers = handlersTelling((language) => heard.push(language));
  await expect(dispatch(handlers, 'app.language', { language: 'klingon' })).rejects.toThrow("app.language: 'language' must be one of 'en', 'de', 'fr'");
  await expect(dispatch(handlers, 'app.language', {})).rejects.toThrow("'language' is missing");
  expect(heard).toEqual([]);
});

test('a shell without a menu (the browser) accepts the call', async () => {
  const handlers = createHandlers({ store: createProjectStore(os.tmpdir()), examplesDir: os.tmpdir(), shell: 'web', version: '0' });
  await expect(dispatch(handlers, 'app.language', { language: 'de' })).resolves.toEqual({ language: 'de' });
});
