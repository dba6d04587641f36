'use strict';
// NXC → .rxe with the real nbc (the Debian package `nbc`) for the stock NXT firmware. nbc's messages
// become ours: each names the behaviour program's line where the generated statement came from
// (generate.js tags statements "// line N"), or says the fault is in the generated runtime.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawnSync } = require('child_process');

const INSTALL_HINT = 'install nbc (Debian: apt-get install nbc) to compile programs for the NXT';

class CompileError extends Error {
  constructor(message, code, problems = []) {
    super(message);
    this.name = 'CompileError';
    this.code = code;
    this.problems = problems;
    this.userFacing = true;
  }
}

/** Whether nbc can be run (no throw): {found: true, version} or {found: false, hint}. */
function findNbc(nbc = 'nbc') {
  const run = spawnSync(nbc, ['-help'], { encoding: 'utf8' });
  if (run.error) return { found: false, hint: INSTALL_HINT };
  const version = /version ([\d.]+[^ ,)]*)/.exec(`${run.stdout}${run.stderr}`);
  return { found: true, version: version ? version[1] : 'unknown' };
}

/** nbc's "# Error: …  File "…" ; line N" blocks as {message, nxcLine}. */
function parseMessages(output) {
  const problems = [];
  const re = /# (Error|Warning): (.*)\r?\n(?:File "[^"]*" ; line (\d+))?/g;
  for (let m = re.exec(output); m; m = re.exec(output)) {
    problems.push({ kind: m[1].toLowerCase(), message: m[2].trim(), nxcLine: m[3] ? Number(m[3]) : null });
  }
  return problems;
}

function programLine(source, nxcLine) {
  const line = nxcLine ? source.split('\n')[nxcLine - 1] : undefined;
  const tag = line && /\/\/ line (\d+)$/.exec(line);
  return tag ? Number(tag[1]) : null;
}

function describe(problem) {
  if (problem.programLine) return `line ${problem.programLine}: ${problem.message} (NXC line ${problem.nxcLine})`;
  if (problem.nxcLine) return `the generated NXC, line ${problem.nxcLine}: ${problem.message}`;
  return problem.message;
}

/**
 * @param {string} source NXC (from generateNxc)
 * @param {{nbc?: string, name?: string}} [options] nbc: the compiler to run
 * @returns {Buffer} the .rxe bytes
 */
function compileNxc(source, { nbc = 'nbc', name = 'program' } = {}) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-nbc-'));
  try {
    const input = path.join(dir, `${name}.nxc`);
    const output = path.join(dir, `${name}.rxe`);
    fs.writeFileSync(input, source);
    const run = spawnSync(nbc, ['-sm-', `-O=${output}`, input], { encoding: 'utf8' });
    if (run.error) {
      throw new CompileError(run.error.code === 'ENOENT' ? `nbc not found: ${INSTALL_HINT}` : `nbc could not run: ${run.error.message}`, 'NBC_MISSING');
    }
    const problems = parseMessages(`${run.stdout}${run.stderr}`).map((p) => ({ ...p, programLine: programLine(source, p.nxcLine) }));
    const errors = problems.filter((p) => p.kind === 'error');
    if (run.status !== 0 || errors.length > 0 || !fs.existsSync(output)) {
      const listed = (errors.length ? errors : problems).map(describe);
      const detail = listed.length ? listed.join('\n') : `${run.stdout}${run.stderr}`.trim() || `exit status ${run.status}`;
      throw new CompileError(`nbc could not compile the program:\n${detail}`, 'NBC_FAILED', problems);
    }
    return fs.readFileSync(output);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

module.exports = { compileNxc, findNbc, parseMessages, CompileError, INSTALL_HINT };
