'use strict';
// The validators of what crosses into the app: the host API's parameter checks for every method,
// the robot profile schema, and the evolver's settings and fitness spec.
const { createHandlers } = require('../../app/host/handlers');
const { checkParams } = require('../../app/host/validate');
const { profileProblem } = require('../../sim/profile-check');
const { resolveSettings, PARAMETERS } = require('../../evolver/settings');
const { resolveFitnessSpec } = require('../../evolver/fitness');
const { DEFAULT_PROFILE } = require('../../sim/profile');
const { mutateJson, oddValue, isUserFacing } = require('../mutate');

const NO_ROBOT = new Proxy({}, { get: () => () => {} });
const HANDLERS = createHandlers({ store: { root: '/nowhere' }, examplesDir: '/nowhere', shell: 'web', version: '0', robot: NO_ROBOT });
const METHODS = Object.keys(HANDLERS);
const PROFILE = JSON.parse(JSON.stringify(DEFAULT_PROFILE));
const SETTINGS = Object.fromEntries(Object.entries(PARAMETERS).filter(([, p]) => p.default !== undefined).map(([k, p]) => [k, p.default]));

module.exports = {
  name: 'validators',
  ciCount: 1000, // the fast suite's short pass: a few seconds on a loaded machine
  about: 'host checkParams of every method, profileProblem, resolveSettings and resolveFitnessSpec',
  generate: (random) => {
    const method = random.pick(METHODS);
    const params = Object.fromEntries(Object.keys(HANDLERS[method].params || {}).filter(() => random.chance(0.8)).map((k) => [k, oddValue(random)]));
    if (random.chance(0.2)) params[random.pick(['extra', '__proto__', 'name'])] = oddValue(random);
    return {
      method, params: random.chance(0.05) ? oddValue(random) : params,
      profile: mutateJson(PROFILE, random),
      settings: mutateJson(SETTINGS, random),
      fitness: mutateJson({ kind: 'maze', arenas: ['maze1'], steps: 300, omega: 1, seeds: 1, profile: {} }, random),
    };
  },
  run({ method, params, profile, settings, fitness }) {
    let accepted = 0;
    const attempt = (fn) => {
      try { fn(); accepted += 1; } catch (err) { if (!isUserFacing(err)) throw err; }
    };
    attempt(() => checkParams(method, HANDLERS[method].params || {}, params));
    const problem = profileProblem(profile);
    if (problem !== null && (typeof problem.path !== 'string' || typeof problem.expected !== 'string')) throw new Error('profileProblem gave a malformed problem');
    attempt(() => resolveSettings(settings));
    attempt(() => resolveFitnessSpec(fitness));
    return accepted ? 'accepted' : 'rejected';
  },
};
