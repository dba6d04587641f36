'use strict';
// Node-only file glue for the evolver's CLI commands: finding grammars (by path or shipped short
// name), loading arenas (built-in name or file), and writing an `--out` folder.
const fs = require('fs');
const path = require('path');
const lang = require('../lang');
const { parseGrammar, analyseGrammarText } = require('./grammar');
const { getArena, parseArenaText, builtInNames } = require('../sim/arenas');
const { runEpisode } = require('../sim/episode');

const GRAMMARS_DIR = path.join(__dirname, '..', 'grammars');

function userError(message) {
  const err = new Error(message);
  err.userFacing = true;
  return err;
}

/** Shipped grammars' short names (file names without .bnf). */
function shippedGrammars() {
  return fs.readdirSync(GRAMMARS_DIR).filter((f) => f.endsWith('.bnf')).map((f) => f.slice(0, -4)).sort();
}

/** A path to an existing file, or a shipped grammar's short name → {text, source}. */
function readGrammarSource(nameOrPath) {
  let file = nameOrPath;
  if (!fs.existsSync(file) && /^[a-z0-9-]+$/i.test(nameOrPath)) file = path.join(GRAMMARS_DIR, `${nameOrPath}.bnf`);
  if (!fs.existsSync(file)) {
    throw userError(`grammar '${nameOrPath}' is neither a file nor a shipped grammar (${shippedGrammars().join(', ')})`);
  }
  return { text: fs.readFileSync(file, 'utf8'), source: path.basename(file) };
}

function loadGrammar(nameOrPath) {
  const { text, source } = readGrammarSource(nameOrPath);
  return parseGrammar(text, { source });
}

function analyseGrammarFile(nameOrPath) {
  const { text, source } = readGrammarSource(nameOrPath);
  return { source, ...analyseGrammarText(text, { source }) };
}

/** A built-in arena name or an arena file; the result is a plain (cloneable) arena object. */
function loadArena(nameOrFile) {
  if (builtInNames().includes(nameOrFile)) return getArena(nameOrFile);
  if (!fs.existsSync(nameOrFile)) {
    throw userError(`arena '${nameOrFile}' is neither a built-in arena (${builtInNames().join(', ')}) nor a file`);
  }
  return parseArenaText(fs.readFileSync(nameOrFile, 'utf8'), path.basename(nameOrFile));
}

/** The program in the language's canonical layout (the phenotype itself if it does not parse). */
function readable(phenotype) {
  try {
    return lang.print(lang.parse(phenotype));
  } catch (err) {
    if (err && err.userFacing) return phenotype;
    throw err;
  }
}

/**
 * Writes results.json, best.txt and one PNG per gallery entry (trail + heatmap on the first
 * arena), named by rank and fitness as the thesis named its exported views.
 * @param {{dir, result, arena, steps, omega, profile, galleries: {name: entries}}} what
 */
function writeResults({ dir, result, arena, steps, omega, profile, galleries }) {
  const { renderPng } = require('../sim/draw/png-node'); // loaded only here: the native canvas is slow to load
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(path.join(dir, 'results.json'), JSON.stringify(result, null, 1) + '\n');
  if (result.best) fs.writeFileSync(path.join(dir, 'best.txt'), readable(result.best.phenotype) + '\n');
  const written = [];
  for (const [name, entries] of Object.entries(galleries)) {
    entries.forEach((entry, i) => {
      const episode = runEpisode({ program: lang.parse(entry.phenotype), arena, profile, steps, omega });
      const caption = `${name} ${i + 1}: ${entry.fitness.toFixed(1)}`;
      const png = renderPng({ arena, result: episode, profile, width: 480, show: { trail: true, heatmap: true, robot: true }, caption });
      const file = path.join(dir, `${name}-${String(i + 1).padStart(2, '0')}-${Math.round(entry.fitness)}.png`);
      fs.writeFileSync(file, png);
      written.push(file);
    });
  }
  return written;
}

module.exports = { shippedGrammars, loadGrammar, analyseGrammarFile, loadArena, readable, writeResults, GRAMMARS_DIR };
