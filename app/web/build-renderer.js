'use strict';
// Bundles the renderer (app/renderer/main.js and the simulator worker) with esbuild into
// app/renderer/dist/, and copies Blockly's media there so nothing is fetched from the network.
const fs = require('fs');
const path = require('path');
const esbuild = require('esbuild');

const RENDERER_DIR = path.join(__dirname, '..', 'renderer');
const DIST_DIR = path.join(RENDERER_DIR, 'dist');
const BLOCKLY_MEDIA = path.join(path.dirname(require.resolve('blockly')), 'media');

async function buildRenderer({ minify = false } = {}) {
  await esbuild.build({
    entryPoints: {
      app: path.join(RENDERER_DIR, 'main.js'),
      'sim-worker': path.join(RENDERER_DIR, 'sim-worker.js'),
    },
    outdir: DIST_DIR,
    bundle: true,
    format: 'iife',
    platform: 'browser',
    target: ['chrome120'],
    sourcemap: true,
    minify,
    logLevel: 'silent',
  });
  fs.cpSync(BLOCKLY_MEDIA, path.join(DIST_DIR, 'media'), { recursive: true });
  return DIST_DIR;
}

module.exports = { buildRenderer, RENDERER_DIR, DIST_DIR };
