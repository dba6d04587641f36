'use strict';
// The examples menu: behaviour programs (.txt) and whole projects (.evobot) shipped in examples/.
const fs = require('fs/promises');
const path = require('path');

/** The first comment line of a program, without its ';', as the menu title. */
function titleOf(file, text) {
  const comment = text.split('\n').map((l) => l.trim()).find((l) => l.startsWith(';'));
  const fromComment = comment && comment.replace(/^;+\s*/, '').trim();
  return fromComment || path.basename(file).replace(/\.(txt|evobot)$/, '').replace(/[-_]/g, ' ');
}

async function listExamples(dir) {
  let names;
  try {
    names = await fs.readdir(dir);
  } catch (err) {
    if (err.code === 'ENOENT') return [];
    throw err;
  }
  const files = names.filter((n) => /\.(txt|evobot)$/.test(n)).sort();
  return Promise.all(files.map(async (file) => {
    const text = await fs.readFile(path.join(dir, file), 'utf8');
    return {
      file,
      kind: file.endsWith('.evobot') ? 'project' : 'program',
      title: file.endsWith('.evobot') ? file.replace(/\.evobot$/, '') : titleOf(file, text),
      text,
    };
  }));
}

module.exports = { listExamples, titleOf };
