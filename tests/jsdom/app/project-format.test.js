'use strict';
const fs = require('fs');
const path = require('path');
const { newProject, serializeProject, parseProjectText, fileNameFor, PROJECT_VERSION } = require('../../../app/renderer/project-format');
const { GRAMMAR_NAMES, defaultEvolution } = require('../../../app/renderer/evolve/settings');

describe('.evobot project files', () => {
  test('a saved project reads back the same', () => {
    const project = newProject({ title: 'Roamer', arena: 'colour', text: 'forward\n' });
    project.program.workspace = { blocks: { languageVersion: 0, blocks: [] } };
    project.run = { steps: 500, seed: 7 };
    expect(parseProjectText(serializeProject(project), 'r.evobot')).toEqual(project);
  });

  test('a damaged file names the file and where the JSON breaks', () => {
    const text = serializeProject(newProject()).replace('"title"', '"title" "x"');
    expect(() => parseProjectText(text, 'broken.evobot')).toThrow(/^broken\.evobot is damaged: it is not valid JSON \(line 4, col \d+: [^)]+\)\. It was not changed\.$/);
  });

  test('a truncated file says it ends early and at which line, with the parser giving no position', () => {
    const whole = serializeProject(newProject());
    const cut = whole.slice(0, whole.indexOf('"program"') + '"program": {'.length);
    const lines = cut.split('\n').length;
    expect(() => parseProjectText(cut, 'cut.evobot')).toThrow(new RegExp(`^cut\\.evobot is damaged: it is not valid JSON: it ends early \\(line ${lines}, after "\\\\"program\\\\": \\{"\\)\\. It was not changed\\.$`));
    expect(() => parseProjectText('  \n', 'empty.evobot')).toThrow(/empty\.evobot is damaged: it is not valid JSON: it is empty\./);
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

  describe('the evolution section (the evolve panel\'s settings)', () => {
    const withEvolution = (evolution) => JSON.stringify({ ...newProject(), evolution });

    test('a new project starts as the evolve panel first opens', () => {
      expect(newProject().evolution).toEqual(defaultEvolution());
    });

    test('every setting reads back; fields this version does not know are kept', () => {
      const evolution = {
        ...newProject().evolution, mode: 'explore', fitness: 'food', arenas: ['santa-fe', 'maze3'], grammar: 'toolbox',
        grammarText: '<program> ::= forward\n', useLocks: true, startFromProgram: true, duration: 4, population: 700,
        generationGap: 0.5, seed: 12, workers: 3, samples: 9, exploreAngles: true, laterSetting: 'kept',
      };
      expect(parseProjectText(withEvolution(evolution), 'l.evobot').evolution).toEqual(evolution);
    });

    test('a bad field names the file and the field and says what it must be', () => {
      const bad = (over) => () => parseProjectText(withEvolution({ ...newProject().evolution, ...over }), 'lesson.evobot');
      expect(bad({ population: 'lots' })).toThrow('lesson.evobot: evolution.population: expected a whole number from 2 to 1000000, got "lots"');
      expect(bad({ grammar: 'fancy' })).toThrow(`lesson.evobot: evolution.grammar: expected one of ${GRAMMAR_NAMES.join(', ')}, got "fancy"`);
      expect(bad({ arenas: ['maze1', 'mars'] })).toThrow('lesson.evobot: evolution.arenas: expected a list of one or more built-in arena names, got ["maze1","mars"]');
      expect(bad({ arenas: [] })).toThrow(/evolution\.arenas: expected a list of one or more/);
      expect(bad({ fitness: 'speed' })).toThrow('lesson.evobot: evolution.fitness: expected one of maze, codelength, food, got "speed"');
      expect(bad({ generationGap: 0 })).toThrow('lesson.evobot: evolution.generationGap: expected a number above 0, up to 1, got 0');
      expect(bad({ useLocks: 'yes' })).toThrow('lesson.evobot: evolution.useLocks: expected true or false, got "yes"');
      expect(bad({ workers: 9 })).toThrow('lesson.evobot: evolution.workers: expected a whole number from 0 to 8, got 9');
      expect(bad({ grammarText: 42 })).toThrow('lesson.evobot: evolution.grammarText: expected the grammar as text, or null, got 42');
      expect(() => parseProjectText(withEvolution([1]), 'lesson.evobot')).toThrow('lesson.evobot: evolution: expected an object of evolution settings, got [1]');
    });

    test('older files open: missing fields get the panel\'s defaults, and the placeholder nobody chose counts as none', () => {
      const partial = parseProjectText(withEvolution({ grammar: 'maze', population: 50 }), 'old.evobot').evolution;
      expect(partial).toEqual({ ...defaultEvolution(), grammar: 'maze', population: 50 });
      const placeholder = { grammar: 'maze', fitness: 'maze', runs: 3, generations: 5, population: 100, generationGap: 0.87, crossover: 0.94, mutation: 0.92, maxWraps: 3 };
      expect(parseProjectText(withEvolution(placeholder), 'old.evobot').evolution).toEqual(defaultEvolution());
      // The same values with one changed were chosen by someone: they are kept.
      expect(parseProjectText(withEvolution({ ...placeholder, runs: 4 }), 'old.evobot').evolution).toMatchObject({ ...placeholder, runs: 4 });
    });

    test('the last search\'s gallery reads back; a bad card is named by its place', () => {
      const gallery = {
        kind: 'explore', goal: 'food', grammarLabel: 'santa-fe', seed: 3, replay: { arenas: ['santa-fe'], steps: 600, seed: 3, fitness: 'food' },
        top: [{ phenotype: 'if food-ahead? [ forward ] left 90', score: 11, found: { run: 0, generation: 4 } }], bottom: [],
      };
      expect(parseProjectText(withEvolution({ ...newProject().evolution, gallery }), 'g.evobot').evolution.gallery).toEqual(gallery);
      const bad = (over) => () => parseProjectText(withEvolution({ ...newProject().evolution, gallery: { ...gallery, ...over } }), 'g.evobot');
      expect(bad({ top: [gallery.top[0], { ...gallery.top[0], phenotype: 'forward [' }] })).toThrow('g.evobot: evolution.gallery.top[1].phenotype: expected a behaviour program as text, got "forward ["');
      expect(bad({ bottom: [{ ...gallery.top[0], score: 'high' }] })).toThrow('g.evobot: evolution.gallery.bottom[0].score: expected a number, got "high"');
      expect(bad({ top: Array(25).fill(gallery.top[0]) })).toThrow(/^g\.evobot: evolution\.gallery\.top: expected a list of at most 24 cards/);
      expect(bad({ replay: { ...gallery.replay, arenas: ['moon'] } })).toThrow('g.evobot: evolution.gallery.replay.arenas: expected a list of one or more built-in arena names, got ["moon"]');
      expect(bad({ replay: undefined })).toThrow('g.evobot: evolution.gallery.replay: expected an object {arenas, steps, seed, fitness}, got nothing');
      expect(bad({ goal: 'maze' })).toThrow('g.evobot: evolution.gallery.goal: expected one of reach, interesting, food, got "maze"');
      expect(() => parseProjectText(withEvolution({ ...newProject().evolution, gallery: 'cards' }), 'g.evobot')).toThrow('g.evobot: evolution.gallery: expected a saved gallery (an object) or null, got "cards"');
    });

    test('the grammar names are the toolbox and exactly the grammars the app ships', () => {
      const root = path.join(__dirname, '..', '..', '..');
      const onDisk = fs.readdirSync(path.join(root, 'grammars')).filter((f) => f.endsWith('.bnf')).map((f) => f.replace(/\.bnf$/, ''));
      const bundled = [...fs.readFileSync(path.join(root, 'app/renderer/evolve/shipped-grammars.js'), 'utf8').matchAll(/grammars\/([\w-]+)\.bnf/g)].map((m) => m[1]);
      expect([...GRAMMAR_NAMES].sort()).toEqual(['toolbox', ...onDisk].sort());
      expect([...bundled].sort()).toEqual([...onDisk].sort());
    });
  });
});
