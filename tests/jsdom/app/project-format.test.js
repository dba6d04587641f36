'use strict';
const { newProject, serializeProject, parseProjectText, fileNameFor, PROJECT_VERSION } = require('../../../app/renderer/project-format');

describe('.evobot project files', () => {
  test('a saved project reads back the same', () => {
    const project = newProject({ title: 'Roamer', arena: 'colour', text: 'forward\n' });
    project.program.workspace = { blocks: { languageVersion: 0, blocks: [] } };
    project.run = { steps: 500, seed: 7 };
    expect(parseProjectText(serializeProject(project), 'r.evobot')).toEqual(project);
  });

  test('a damaged file names the file and where the JSON breaks', () => {
    const text = serializeProject(newProject()).replace('"title"', '"title" "x"');
    expect(() => parseProjectText(text, 'broken.evobot')).toThrow(/^broken\.evobot is damaged: it is not valid JSON \(line 4, col \d+\)\. It was not changed\.$/);
  });

  test('a newer version is refused with a clear message', () => {
    const data = { ...newProject(), version: PROJECT_VERSION + 1 };
    expect(() => parseProjectText(JSON.stringify(data), 'future.evobot')).toThrow(/future\.evobot was saved by a newer Evobot Studio \(project version 2; this one reads up to 1\)/);
  });

  test('bad fields are named by their path', () => {
    const data = newProject();
    data.run.steps = 'ten';
    expect(() => parseProjectText(JSON.stringify(data), 'p.evobot')).toThrow('p.evobot: run.steps: expected a whole number from 1 to 100000, got "ten"');
    expect(() => parseProjectText('{"format":"other"}', 'x.evobot')).toThrow(/not an Evobot Studio project/);
    const noText = newProject();
    delete noText.program.text;
    expect(() => parseProjectText(JSON.stringify(noText), 'p.evobot')).toThrow('p.evobot: program.text: expected the program as text, got nothing');
  });

  test('missing optional parts get their defaults', () => {
    const { view, evolution, profile, ...rest } = newProject({ title: 'Old' });
    const project = parseProjectText(JSON.stringify(rest), 'old.evobot');
    expect(project.view).toEqual(view);
    expect(project.evolution).toEqual(evolution);
    expect(project.profile).toEqual(profile);
  });

  test('file names keep letters of any language and drop path characters', () => {
    expect(fileNameFor('Mein Roboter: Ü/1')).toBe('Mein Roboter Ü1.evobot');
    expect(fileNameFor('  ../..  ')).toBe('Untitled.evobot');
  });
});
