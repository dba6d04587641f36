'use strict';
// A lesson step's or challenge's starting project (lessons/format.js's setting) as an app
// project: its arena, step budget, seed, robot profile and starter program.
const { newProject } = require('../project-format');

function projectFromSetting(setting, title) {
  const project = newProject({ title, arena: setting.arena.name, text: setting.program || '' });
  return {
    ...project,
    arena: { name: setting.arena.name, custom: setting.arena.custom },
    run: { steps: setting.steps, seed: setting.seed },
    profile: { ...setting.profile },
    program: setting.workspace ? { text: setting.program || '', workspace: setting.workspace } : project.program,
  };
}

module.exports = { projectFromSetting };
