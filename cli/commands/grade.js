'use strict';
// `evobot grade --challenge C (--program P | --folder D) [--json]`: runs each handed-in program in
// the challenge's setting and prints its stars and checks (lessons/: the app's own definition of
// success). A file that cannot be read or run is reported in its row; the others are still graded.
const fs = require('fs');
const path = require('path');
const { parseOptions, UsageError } = require('../args');
const { readInput, userError } = require('../../blocks/read-input-node');
const { parseDocument, validateChallenge, textIn } = require('../../lessons/format');
const { gradeProgram } = require('../../lessons/run');
const { describeCheck, describeActual, missingForNextStar } = require('../../lessons/checks');
const { readSubmission, isSubmissionFile } = require('../../lessons/submission');

const summary = 'grade handed-in programs against a challenge (stars and checks)';
const synopsis = 'evobot grade --challenge <file> (--program <file|-> | --folder <dir>) [--json]';
const OPTIONS = {
  challenge: { type: 'string', arg: 'file', help: 'the challenge file (docs/lessons.md)' },
  program: { type: 'string', arg: 'file|-', help: "one pupil's work: a hand-in, a project (.evobot) or a program as text" },
  folder: { type: 'string', arg: 'dir', help: "a class's hand-ins: every .json, .evobot and .txt file in it" },
  json: { type: 'boolean', default: false, help: 'print one JSON document on stdout' },
};

const GROUPS = [['success', 'to pass'], ['two', 'for ★★'], ['three', 'for ★★★']];

/** One graded submission (or the reason it could not be graded), as --json prints it. */
function gradeOne(challenge, file, text) {
  try {
    const submission = readSubmission(text, file);
    const { run, stars, outcomes } = gradeProgram(challenge, submission.programText, { source: file, evolvedFrom: submission.evolvedFrom });
    const { goalReached, steps, moves, turns, bumps, foodEaten } = run.result;
    const checks = GROUPS.flatMap(([group]) => outcomes[group].map((o) => ({
      group, ...o.check, passed: o.passed, actual: o.actual, says: describeCheck(o.check), measured: describeActual(o),
    })));
    const missing = missingForNextStar(outcomes);
    return {
      file, name: submission.name, stars, goalReached, steps, moves, turns, bumps, foodEaten, codelength: run.result.fitness.codelength, checks,
      nextStar: missing && { group: missing.group, needs: missing.failed.map((o) => `${describeCheck(o.check)} (${describeActual(o)})`) },
    };
  } catch (err) {
    if (!err.userFacing) throw err;
    return { file, name: path.basename(file).replace(/\.[^.]*$/, ''), error: err.message };
  }
}

const starText = (n) => '★'.repeat(n) + '☆'.repeat(3 - n);

function describeOne(row) {
  if (row.error) return `${row.name}: cannot grade: ${row.error}\n`;
  const lines = [`${row.name}: ${starText(row.stars)} ${row.stars} star${row.stars === 1 ? '' : 's'}, ${row.goalReached ? 'goal reached' : 'goal not reached'}, ${row.steps} steps`];
  for (const [group, label] of GROUPS) {
    for (const c of row.checks.filter((x) => x.group === group)) lines.push(`  ${c.passed ? '✓' : '✗'} ${label}: ${c.says} (${c.measured})`);
  }
  return lines.join('\n') + '\n';
}

const GROUP_LABEL = Object.fromEntries(GROUPS);

/** What a row lacks for its next star, e.g. "to pass: reach the goal (not reached)"; '' at three stars. */
const nextStarText = (row) => (row.nextStar ? `${GROUP_LABEL[row.nextStar.group]}: ${row.nextStar.needs.join('; ')}` : '');

function describeClass(title, rows) {
  const width = Math.max(4, ...rows.map((r) => r.name.length));
  const lines = [`${title}: ${rows.length} hand-in${rows.length === 1 ? '' : 's'}`, `${'name'.padEnd(width)}  stars  steps  goal  missing`];
  for (const r of rows) {
    lines.push(r.error ? `${r.name.padEnd(width)}  cannot grade: ${r.error}` : `${r.name.padEnd(width)}  ${starText(r.stars)}    ${String(r.steps).padStart(5)}  ${(r.goalReached ? 'yes' : 'no').padEnd(4)}  ${nextStarText(r)}`.trimEnd());
  }
  return lines.join('\n') + '\n';
}

function folderFiles(dir) {
  let names;
  try {
    names = fs.readdirSync(dir);
  } catch (err) {
    throw userError(`cannot read folder '${dir}': ${err.code === 'ENOENT' ? 'no such folder' : err.message}`);
  }
  return names.filter(isSubmissionFile).sort().map((name) => path.join(dir, name)).filter((file) => fs.statSync(file).isFile());
}

async function run(argv, io) {
  const options = parseOptions(argv, OPTIONS);
  if (!options.challenge) throw new UsageError('--challenge <file> is required');
  if (Boolean(options.program) === Boolean(options.folder)) throw new UsageError('give either --program <file|-> or --folder <dir>');
  const source = await readInput(options.challenge, io, 'challenge');
  const challenge = parseDocument(source.text, source.name, validateChallenge);
  const title = textIn(challenge.title, 'en');
  if (options.program) {
    const input = await readInput(options.program, io, 'program');
    const row = gradeOne(challenge, input.name, input.text);
    io.stdout(options.json ? JSON.stringify({ challenge: title, ...row }) + '\n' : `${title}\n${describeOne(row)}`);
    return row.error ? 1 : 0;
  }
  // A folder of the challenge's own file would grade it as a pupil: leave it out.
  const challengePath = path.resolve(options.challenge);
  const rows = folderFiles(options.folder).filter((f) => path.resolve(f) !== challengePath)
    .map((file) => gradeOne(challenge, file, fs.readFileSync(file, 'utf8')));
  io.stdout(options.json ? JSON.stringify({ challenge: title, results: rows }) + '\n' : describeClass(title, rows));
  return rows.some((r) => r.error) ? 1 : 0;
}

module.exports = { summary, synopsis, options: OPTIONS, run };
