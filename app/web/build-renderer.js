'use strict';
// Bundles the renderer (app/renderer/main.js and the simulator worker) with esbuild into
// app/renderer/dist/, and copies Blockly's media there so nothing is fetched from the network.
// Each output file is replaced atomically, so a page loading while another host rebuilds
// never reads half a bundle.
const fs = require('fs');
const path = require('path');
const esbuild = require('esbuild');

const RENDERER_DIR = path.join(__dirname, '..', 'renderer');
const DIST_DIR = path.join(RENDERER_DIR, 'dist');
const BLOCKLY_MEDIA = path.join(path.dirname(require.resolve('blockly')), 'media');

function replaceFile(file, contents) {
  const tmp = `${file}.${process.pid}.tmp`;
  fs.writeFileSync(tmp, contents);
  fs.renameSync(tmp, file);
}

function copyMedia() {
  const target = path.join(DIST_DIR, 'media');
  fs.mkdirSync(target, { recursive: true });
  for (const name of fs.readdirSync(BLOCKLY_MEDIA)) {
    const from = path.join(BLOCKLY_MEDIA, name);
    const to = path.join(target, name);
    if (!fs.existsSync(to) || fs.statSync(to).size !== fs.statSync(from).size) replaceFile(to, fs.readFileSync(from));
  }
}

async function buildRenderer({ minify = false } = {}) {
  const result = await esbuild.build({
    entryPoints: {
      app: path.join(RENDERER_DIR, 'main.js'),
      'sim-worker': path.join(RENDERER_DIR, 'sim-worker.js'),
      'evolve-worker': path.join(RENDERER_DIR, 'evolve', 'evolve-worker.js'),
      'evolve-eval-worker': path.join(RENDERER_DIR, '..', '..', 'evolver', 'worker-web.js'),
    },
    loader: { '.bnf': 'text' }, // the shipped grammars, bundled for the evolve panel
    outdir: DIST_DIR,
    bundle: true,
    format: 'iife',
    platform: 'browser',
    target: ['chrome120'],
    sourcemap: true,
    minify,
    write: false,
    logLevel: 'silent',
  });
  fs.mkdirSync(DIST_DIR, { recursive: true });
  for (const file of result.outputFiles) replaceFile(file.path, file.contents);
  copyMedia();
  return DIST_DIR;
}

module.exports = { buildRenderer, RENDERER_DIR, DIST_DIR };
