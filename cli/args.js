'use strict';
// A small, strict option parser shared by every `evobot` command.
// Each command declares its options; anything unknown or malformed is a UsageError (exit 2).

class UsageError extends Error {
  constructor(message) {
    super(message);
    this.name = 'UsageError';
  }
}

/**
 * @param {string[]} argv
 * @param {Object<string, {type:'string'|'number'|'integer'|'boolean', default?:*, min?:number, max?:number, choices?:string[], repeat?:boolean}>} spec
 *   keys are option names without the leading dashes, e.g. 'max-wraps'; a `repeat` option may
 *   be given several times and parses to the array of its values (in order)
 * @returns {{options: Object, positional: string[]}}
 */
function parseArgs(argv, spec) {
  const options = {};
  const positional = [];
  for (const [name, def] of Object.entries(spec)) {
    if (def.default !== undefined) options[name] = def.default;
  }
  for (let i = 0; i < argv.length; i++) {
    const token = argv[i];
    if (!token.startsWith('--') || token === '--') {
      positional.push(token);
      continue;
    }
    let name = token.slice(2);
    let value;
    const eq = name.indexOf('=');
    if (eq >= 0) {
      value = name.slice(eq + 1);
      name = name.slice(0, eq);
    }
    const def = spec[name];
    if (!def) throw new UsageError(`unknown option --${name}`);
    if (def.type === 'boolean') {
      if (value !== undefined && value !== 'true' && value !== 'false') {
        throw new UsageError(`--${name} takes no value (or =true/=false), got '${value}'`);
      }
      options[name] = value !== 'false';
      continue;
    }
    if (value === undefined) {
      if (i + 1 >= argv.length) throw new UsageError(`--${name} needs a value`);
      value = argv[++i];
    }
    const converted = convert(name, def, value);
    if (def.repeat) (options[name] = options[name] || []).push(converted);
    else options[name] = converted;
  }
  return { options, positional };
}

/** The options of a command that takes no other arguments: a stray word (`--stalling-wheels yes`) is a usage error, not ignored. */
function parseOptions(argv, spec) {
  const { options, positional } = parseArgs(argv, spec);
  if (positional.length > 0) throw new UsageError(`unexpected argument '${positional[0]}'`);
  return options;
}

function convert(name, def, raw) {
  if (def.type === 'string') {
    if (def.choices && !def.choices.includes(raw)) {
      throw new UsageError(`--${name} must be one of ${def.choices.join(', ')}; got '${raw}'`);
    }
    return raw;
  }
  const n = Number(raw);
  if (raw.trim() === '' || !Number.isFinite(n)) throw new UsageError(`--${name} expects a number, got '${raw}'`);
  if (def.type === 'integer' && !Number.isInteger(n)) throw new UsageError(`--${name} expects a whole number, got '${raw}'`);
  if (def.min !== undefined && n < def.min) throw new UsageError(`--${name} must be at least ${def.min}, got ${raw}`);
  if (def.max !== undefined && n > def.max) throw new UsageError(`--${name} must be at most ${def.max}, got ${raw}`);
  return n;
}

/** `--name <arg>` as the usage text shows it. */
function optionLabel(name, def) {
  if (def.type === 'boolean') return `--${name}`;
  const arg = def.arg || (def.choices ? def.choices.join('|') : def.type === 'string' ? 'text' : def.type === 'integer' ? 'N' : 'number');
  return `--${name} <${arg}>`;
}

/**
 * A command's usage text, generated from the same option table parseArgs reads, so the two
 * cannot disagree. An option's `help` says what it is for; its default is shown when it has one.
 * @param {string} synopsis e.g. 'evobot run --arena <name|file> --program <file|-> [options]'
 * @param {string} summary one line
 * @param {Object} spec the option table
 */
function formatUsage(synopsis, summary, spec) {
  const rows = Object.entries(spec).map(([name, def]) => {
    const shown = def.default !== undefined && def.default !== false ? ` (default ${def.default})` : '';
    return [optionLabel(name, def), `${def.help || ''}${shown}`.trim()];
  });
  const width = Math.min(30, Math.max(0, ...rows.map(([label]) => label.length)));
  const lines = rows.map(([label, text]) => (text ? `  ${label.padEnd(width)}  ${text}` : `  ${label}`).trimEnd());
  return `usage: ${synopsis}\n${summary}\n${lines.length ? `\noptions:\n${lines.join('\n')}\n` : ''}`;
}

module.exports = { parseArgs, parseOptions, formatUsage, UsageError };
