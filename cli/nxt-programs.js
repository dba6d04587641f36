'use strict';
// `evobot nxt upload` and `evobot nxt run --on-brick`: a program compiled by nbc (or an .rxe) written
// to the brick and run there with no cable in the loop (nxt-bridge/on-brick.js); the report is
// `evobot run`'s counters from the program's result file.
const fs = require('fs');
const path = require('path');
const { UsageError } = require('./args');
const { generateNxc } = require('../nxc/generate');
const { compileNxc } = require('../nxc/compile-node');
const { uploadFile, runOnBrick, stopOnBrick, stopWhenBack, fileNameError, outcomeOf } = require('../nxt-bridge/on-brick');

const BAR = 30;

/** The brick file name for a program file: its base name, cut to 15 characters, with .rxe. */
function brickName(file) {
  const base = path.basename(file).replace(/\.[^.]*$/, '').replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 15) || 'program';
  return `${base}.rxe`;
}

/** The .rxe to upload: --rxe as given, or --program compiled by nbc for the run's step budget and goal. */
async function executableOf(options, io, readProgram) {
  if (Boolean(options.rxe) === Boolean(options.program)) throw new UsageError('give the program as exactly one of --program F or --rxe F.rxe');
  if (options.rxe) {
    if (!fs.existsSync(options.rxe)) throw Object.assign(new Error(`--rxe: no such file '${options.rxe}'`), { userFacing: true });
    return { bytes: fs.readFileSync(options.rxe), fileName: options['file-name'] || brickName(options.rxe) };
  }
  const program = await readProgram(options.program, io);
  const nxc = generateNxc(program, undefined, { steps: options.steps, goal: options.goal, goalColour: options['goal-colour'] });
  const fileName = options['file-name'] || brickName(options.program === '-' ? 'program' : options.program);
  return { bytes: compileNxc(nxc, { nbc: process.env.EVOBOT_NBC || 'nbc' }), fileName };
}

/**
 * The upload's progress on stderr: on a terminal a bar redrawn in place; piped or to a file
 * (io.stderrIsTTY false) one whole line when the file is on the brick, no carriage returns.
 */
function progressBar(io, fileName) {
  if (!io.stderrIsTTY) {
    return ({ sent, total }) => {
      if (sent === total) io.stderr(`${fileName}: ${total} bytes uploaded\n`);
    };
  }
  return ({ sent, total }) => {
    const filled = Math.round((BAR * sent) / Math.max(total, 1));
    io.stderr(`\r${fileName} [${'#'.repeat(filled)}${' '.repeat(BAR - filled)}] ${sent}/${total} bytes${sent === total ? '\n' : ''}`);
  };
}

async function upload(link, options, io, readProgram) {
  const { bytes, fileName } = await executableOf(options, io, readProgram);
  const bad = fileNameError(fileName);
  if (bad) throw new UsageError(`--file-name: ${bad}`);
  return uploadFile(link, fileName, bytes, { onProgress: options.json ? undefined : progressBar(io, fileName) });
}

/** The counters' lines of a robot run's report (tethered or on the brick). */
function counterLines(o) {
  return [
    `steps      ${o.steps}${o.stopped ? ' (stopped)' : ''}`,
    `goal       ${o.goalReached ? 'reached' : 'not reached'}`,
    `moves      ${o.moves}`,
    `turns      ${o.turns}`,
    `obstacles  ${o.obstaclesDetected} steps with an obstacle detected`,
    `bumps      ${o.bumps}`,
    `fitness    maze ${o.fitness.maze}`,
  ];
}

function outcomeText(o) {
  if (o.steps === undefined) return 'stopped before the program ended: no result\n';
  const wheels = `wheels     left ${o.wheels.left}°, right ${o.wheels.right}°, heading ${o.heading}° (from the turns)`;
  return [...counterLines(o), wheels].join('\n') + '\n';
}

/**
 * Upload, run, report; Ctrl-C or a lost link stops the program (motors coast): after a lost link,
 * once the brick answers again on a reopened link (`reopen`).
 */
async function runUploaded(link, options, io, readProgram, reopen) {
  const uploaded = await upload(link, options, io, readProgram);
  let interrupted = false;
  const onSignal = () => {
    interrupted = true;
    io.stderr('stopping the program on the brick…\n');
  };
  process.once('SIGINT', onSignal);
  try {
    if (!options.json) io.stderr(`running ${uploaded.fileName} on the brick…\n`);
    const result = await runOnBrick(link, uploaded.fileName, { pollMs: options['on-brick-poll'], shouldStop: () => interrupted });
    const outcome = outcomeOf(result, options.steps);
    io.stdout(options.json ? `${JSON.stringify(outcome)}\n` : outcomeText(outcome));
    return 0;
  } catch (err) {
    const stopped = await stopAfterFailure(link, reopen, io, () => interrupted);
    throw Object.assign(err, { userFacing: true, message: `run on the brick failed: ${err.message}; ${stopped}` });
  } finally {
    process.removeListener('SIGINT', onSignal);
  }
}

// The run failed (most often the link was lost): stop the program on the brick, on this link if it
// still answers, else on a new one once the brick is back. Says what became of the program.
async function stopAfterFailure(link, reopen, io, interrupted) {
  if (!link.closed) {
    try {
      await stopOnBrick(link);
      return 'the program was stopped (motors coast)';
    } catch {
      await link.close('lost').catch(() => {});
    }
  }
  io.stderr('the link to the NXT is lost; the program runs on: waiting for the brick to answer again to stop it (Ctrl-C gives up)…\n');
  return (await stopWhenBack(reopen, { giveUp: interrupted }))
    ? 'the program was stopped (motors coast) once the brick answered again'
    : 'the brick did not answer again: the program may still be running on it';
}

module.exports = { progressBar, upload, runUploaded, brickName, counterLines };
