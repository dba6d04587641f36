'use strict';
// The independent client of the conformance tests: nxt-python (PyPI, pinned in .ci/run) in
// .venv-nxt (or NXT_PYTHON), over socat's real ptys. pythonTest(file) is jest's test where both are
// here; in CI their absence fails the file, elsewhere it is skipped loudly (never taken for a pass).
const fs = require('fs');
const path = require('path');
const { haveSocat } = require('./socat');

const ROOT = path.join(__dirname, '../../..');
const PYTHON = process.env.NXT_PYTHON || path.join(ROOT, '.venv-nxt/bin/python');

function pythonTest(testFile) {
  const ready = fs.existsSync(PYTHON) && haveSocat();
  if (!ready && process.env.CI === 'true') {
    test(`nxt-python is installed (CI must run ${testFile})`, () => {
      throw new Error(`no nxt-python at ${PYTHON}: .ci/run creates .venv-nxt and installs it`);
    });
  } else if (!ready) {
    console.warn(`\n*** ${testFile} SKIPPED: no nxt-python venv at ${PYTHON} (or no socat).\n` +
      '*** Create it: python3 -m venv .venv-nxt && .venv-nxt/bin/pip install nxt-python==3.5.1\n');
  }
  return ready ? test : test.skip;
}

module.exports = { PYTHON, pythonTest };
