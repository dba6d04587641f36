'use strict';
// Project files: a new project with its fields (arena.custom, profile, run, evolution, view)
// changed at random, as JSON text; what reads must run in the simulator as the app would run it:
// the project-to-simulator path.
const { newProject, parseProjectText } = require('../../app/renderer/project-format');
const { getArena } = require('../../sim/arenas');
const { runEpisode } = require('../../sim/episode');
const { makeProfile, DEFAULT_PROFILE } = require('../../sim/profile');
const lang = require('../../lang');
const { mutateJson, mutateText, isUserFacing } = require('../mutate');

const BASE = {
  ...newProject({ text: 'ifelse obstacle-ahead? [ left ] [ forward ]' }),
  profile: JSON.parse(JSON.stringify({ ...DEFAULT_PROFILE, colourTable: { green: DEFAULT_PROFILE.colourTable.green }, noise: { turnDeg: 1 } })),
};
const WITH_ARENA = { ...BASE, arena: { name: 'mine', custom: { ...JSON.parse(JSON.stringify(getArena('colour'))), name: 'mine' } } };

module.exports = {
  name: 'project',
  ciCount: 100, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'app/renderer/project-format parseProjectText, then the project run in the simulator (arena, profile, steps, seed)',
  generate: (random) => {
    const text = JSON.stringify(mutateJson(random.chance(0.5) ? WITH_ARENA : BASE, random, random.int(4)));
    return random.chance(0.1) ? mutateText(text, random) : text;
  },
  run(text) {
    let project;
    try {
      project = parseProjectText(text, 'fuzz.evobot');
    } catch (err) {
      if (isUserFacing(err)) return 'rejected';
      throw err;
    }
    let program;
    try {
      program = lang.parse(project.program.text);
    } catch (err) {
      if (isUserFacing(err)) return 'rejected';
      throw err;
    }
    const arena = project.arena.custom || project.arena.name;
    runEpisode({ program, arena, profile: makeProfile(project.profile), steps: Math.min(project.run.steps, 20), seed: project.run.seed });
    return 'accepted';
  },
};
