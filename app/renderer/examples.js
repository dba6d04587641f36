'use strict';
// Turns an entry of the examples menu into a project: a shipped .evobot project as it is,
// a behaviour program (.txt) into a new project in the arena it was written for.
const { newProject, parseProjectText } = require('./project-format');

/**
 * The arena a program example belongs to: a `; arena: NAME` comment wins; else the longest
 * arena name in its file name (maze3-solution.txt → maze3); else the colour arena.
 */
function arenaForExample(example, arenaNames) {
  const declared = /^\s*;+\s*arena:\s*([a-z0-9-]+)/im.exec(example.text);
  if (declared && arenaNames.includes(declared[1])) return declared[1];
  const stem = example.file.toLowerCase();
  const named = arenaNames.filter((name) => stem.includes(name)).sort((a, b) => b.length - a.length);
  if (named.length > 0) return named[0];
  if (/line/.test(stem) && arenaNames.includes('line')) return 'line';
  return arenaNames.includes('colour') ? 'colour' : arenaNames[0];
}

/**
 * The step budget a program example asks for with a `; steps: N` comment (a maze solution
 * needs room to reach its goal, the ant to eat every pellet); else the usual 300.
 */
function stepsForExample(example) {
  const declared = /^\s*;+\s*steps:\s*(\d+)/im.exec(example.text);
  const steps = declared ? Number(declared[1]) : NaN;
  return Number.isInteger(steps) && steps >= 1 && steps <= 100000 ? steps : newProject().run.steps;
}

/** A short project title from a file name: maze3-solution.txt → Maze3 solution. */
function titleFromFile(file) {
  const words = file.replace(/\.[a-z]+$/, '').replace(/[-_]+/g, ' ').trim();
  return words.charAt(0).toUpperCase() + words.slice(1);
}

/**
 * The example's title in the UI language: the shipped examples have one in the catalogues
 * (key example_<file stem>); any other keeps the title the host gave it (its first comment).
 */
function exampleTitle(example, t, has) {
  const key = `example_${example.file.replace(/\.[a-z]+$/, '')}`;
  return has(key) ? t(key) : example.title;
}

/** A program example becomes a new project titled `title` (by default from its file name); a project example opens as it is. */
function projectFromExample(example, arenaNames, title = titleFromFile(example.file)) {
  if (example.kind === 'project') return parseProjectText(example.text, example.file);
  const project = newProject({ title, text: example.text, arena: arenaForExample(example, arenaNames) });
  return { ...project, run: { ...project.run, steps: stepsForExample(example) } };
}

module.exports = { arenaForExample, stepsForExample, exampleTitle, projectFromExample, titleFromFile };
