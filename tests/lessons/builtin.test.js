'use strict';
// The built-in lessons: every file is listed and validates, every text is in English, German and
// French, and every step's reference solution passes the step's checks when it is run: in the
// simulator, or (for a robot step) played on the emulated NXT. A redesigned arena that breaks a
// lesson fails here. No step's starter passes it already (else the step asks for nothing).
const fs = require('fs');
const path = require('path');
const { builtInLessons, BUILT_IN_FILES } = require('../../lessons/builtin');
const { runInSetting, settingArena } = require('../../lessons/run');
const { evaluateChecks } = require('../../lessons/checks');
const { makeProfile } = require('../../sim/profile');
const lang = require('../../lang');
const { createRig } = require('../nxt/support/twin-rig');

const DIR = path.join(__dirname, '../../lessons/builtin');
const lessons = builtInLessons();

/** Each step with the setting it runs in (a step without `start` goes on in the one before). */
const steps = lessons.flatMap((lesson) => {
  let setting = null;
  return lesson.steps.map((step, i) => {
    setting = step.start || setting;
    return [`${lesson.id} step ${i + 1}`, step, setting];
  });
});

test('every lesson file is listed, in order, with unique ids; there are eight', () => {
  expect(BUILT_IN_FILES).toEqual(fs.readdirSync(DIR).filter((f) => f.endsWith('.json')).sort());
  expect(lessons).toHaveLength(8);
  expect(new Set(lessons.map((l) => l.id)).size).toBe(8);
  lessons.forEach((l, i) => expect(l.title.en.startsWith(`${i + 1}. `)).toBe(true));
});

// The app's buttons a lesson tells a child to press, by their message keys; the choices whose
// labels are also plain words ("Reach the goal within 150 steps") count only in quotes.
const BUTTONS = ['evolve', 'evGo', 'evOpen', 'run', 'rbPlay', 'rbCalCheck', 'rbCalAdjust', 'rbConnect'];
const QUOTED = ['evGoalReach', 'evGoalInteresting', 'evGoalFood', 'rbCalRecord'];

test('a lesson names each button it tells a child to press as the app labels it in that language', () => {
  const { CATALOGUES } = require('../../app/renderer/catalogues');
  const plain = (text) => text.replace(/[’']/g, "'");
  const named = (text, label) => new RegExp(`(^|[^\\p{L}])${label.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}($|[^\\p{L}])`, 'u').test(plain(text));
  const wrong = [];
  const checked = new Set(); // the buttons some English step names
  for (const lesson of lessons) {
    for (const [i, step] of lesson.steps.entries()) {
      for (const field of ['text', 'hint']) {
        for (const key of [...BUTTONS, ...QUOTED]) {
          const english = plain(CATALOGUES.en[key]);
          if (QUOTED.includes(key) ? !step[field].en.includes(`“${english}”`) : !named(step[field].en, english)) continue;
          checked.add(key);
          for (const language of ['de', 'fr']) {
            if (!named(step[field][language], plain(CATALOGUES[language][key]))) wrong.push(`${lesson.id} steps[${i}].${field} (${language}): no “${CATALOGUES[language][key]}”`);
          }
        }
      }
    }
  }
  expect(wrong).toEqual([]);
  // Not a check of nothing: every listed button is one some lesson names, and so are quoted choices.
  expect(BUTTONS.filter((key) => !checked.has(key))).toEqual([]);
  expect(QUOTED.filter((key) => checked.has(key)).length).toBeGreaterThanOrEqual(3);
});

test('every text exists in English, German and French, and is translated', () => {
  const texts = lessons.flatMap((l) => [[l.id, 'title', l.title], [l.id, 'summary', l.summary],
    ...l.steps.flatMap((s, i) => [['title', s.title], ['text', s.text], ['hint', s.hint]].map(([k, v]) => [l.id, `steps[${i}].${k}`, v]))]);
  for (const [id, field, text] of texts) {
    expect([id, field, text && Object.keys(text).sort()]).toEqual([id, field, ['de', 'en', 'fr']]);
    expect([id, field, text.de !== text.en && text.fr !== text.en]).toEqual([id, field, true]);
  }
});

test('every step has a reference solution that uses only the step\'s blocks', () => {
  for (const [name, step, setting] of steps) {
    expect([name, Boolean(step.solution)]).toEqual([name, true]);
    if (setting.blocks) {
      const outcome = evaluateChecks([{ kind: 'onlyBlocks', blocks: setting.blocks }], { program: lang.parse(step.solution.program) })[0];
      expect([name, outcome.actual]).toEqual([name, []]);
    }
  }
});

const simSteps = steps.filter(([, step]) => !step.solution.onRobot);
test.each(simSteps)('%s: the solution passes in the simulator, the starter does not', (name, step, setting) => {
  const run = runInSetting(setting, step.solution.program, { profile: step.solution.profile, evolvedFrom: step.solution.evolvedFrom });
  const failed = evaluateChecks(step.checks, run).filter((o) => !o.passed).map((o) => [o.check.kind, o.actual]);
  expect(failed).toEqual([]);
  // Where evolution must have written the program, the same text typed by hand does not pass.
  if (step.checks.some((c) => c.kind === 'evolved')) {
    const typed = runInSetting(setting, step.solution.program, { profile: step.solution.profile });
    expect(evaluateChecks(step.checks, typed).filter((o) => !o.passed).map((o) => o.check.kind)).toEqual(['evolved']);
  }
  // A step its own starter passes asks nothing of the child (a calibration step's starter may be
  // the solution: the calibration is what it asks for, and the run without it fails).
  if (step.start && step.start.program) {
    const starter = runInSetting(setting, step.start.program);
    expect(evaluateChecks(step.checks, starter).some((o) => !o.passed)).toBe(true);
  }
});

const robotSteps = steps.filter(([, step]) => step.solution.onRobot);
test.each(robotSteps)('%s: the solution, played on the emulated NXT, passes', async (name, step, setting) => {
  const rig = await createRig({ arena: settingArena(setting), speed: 50, replyTimeoutMs: 10000 });
  try {
    const program = lang.parse(step.solution.program);
    const outcome = await rig.robot.run(program, { steps: setting.steps });
    const run = { result: outcome, program, onRobot: true, profile: step.solution.profile, arena: rig.arena, sensorOffsetCm: makeProfile().sensorOffsetCm };
    expect(evaluateChecks(step.checks, run).filter((o) => !o.passed).map((o) => o.check.kind)).toEqual([]);
    // The same program in the simulator passes everything but the robot check.
    const sim = runInSetting(setting, program);
    expect(evaluateChecks(step.checks, sim).filter((o) => !o.passed).map((o) => o.check.kind)).toEqual(['robot']);
  } finally {
    await rig.robot.terminate();
  }
}, 30000); // the wall follower's 102 steps in Maze I at 50× speed, on a loaded machine
