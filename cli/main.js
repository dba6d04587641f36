'use strict';
// Dispatches `evobot <command> ...` to one module per command (cli/commands/<name>.js).
// A command module exports { summary, run(argv, io) -> Promise<exit code> }.
const fs = require('fs');
const path = require('path');
const { UsageError, formatUsage } = require('./args');

const COMMANDS_DIR = path.join(__dirname, 'commands');

function listCommands() {
  if (!fs.existsSync(COMMANDS_DIR)) return [];
  return fs.readdirSync(COMMANDS_DIR)
    .filter((f) => f.endsWith('.js'))
    .map((f) => f.slice(0, -3))
    .sort();
}

function usage() {
  const lines = ['usage: evobot <command> [options]   (evobot help <command>: its options)', '', 'commands:'];
  for (const name of listCommands()) {
    const cmd = require(path.join(COMMANDS_DIR, name));
    lines.push(`  ${name.padEnd(10)} ${cmd.summary}`);
  }
  return lines.join('\n') + '\n';
}

const defaultIo = {
  stdout: (s) => process.stdout.write(s),
  stderr: (s) => process.stderr.write(s),
  stderrIsTTY: Boolean(process.stderr.isTTY), // progress redrawn in place only on a terminal
  readStdin: () => new Promise((resolve, reject) => {
    let data = '';
    process.stdin.setEncoding('utf8');
    process.stdin.on('data', (d) => { data += d; });
    process.stdin.on('end', () => resolve(data));
    process.stdin.on('error', reject);
  }),
};

/** One command's usage: its own text (commands with subcommands) or one generated from its option table. */
function commandUsage(name, cmd = require(path.join(COMMANDS_DIR, name))) {
  return cmd.usage || formatUsage(cmd.synopsis || `evobot ${name} [options]`, cmd.summary, cmd.options || {});
}

function unknownCommand(name, io) {
  io.stderr(`evobot: unknown command '${name}' (try 'evobot help')\n`);
  return 2;
}

async function main(argv, io = defaultIo) {
  const [name, ...rest] = argv;
  if (!name || name === '--help' || name === 'help') {
    // `evobot help <command>` is that command's usage; `evobot help` the list.
    if (name === 'help' && rest.length) {
      if (!listCommands().includes(rest[0])) return unknownCommand(rest[0], io);
      io.stdout(commandUsage(rest[0]));
      return 0;
    }
    io.stdout(usage());
    return name ? 0 : 2;
  }
  if (!listCommands().includes(name)) return unknownCommand(name, io);
  return runCommand(name, require(path.join(COMMANDS_DIR, name)), rest, io);
}

/** Runs a loaded command (from its source, or from its bundle: cli/command-bundles.js) and maps its errors to exit codes. */
async function runCommand(name, command, rest, io = defaultIo) {
  // A command with subcommands answers `--help` itself (the subcommand's usage, not all of them).
  if (rest.includes('--help') && !command.ownHelp) {
    io.stdout(commandUsage(name, command)); // the loaded module: a bundled command's sources are not read again
    return 0;
  }
  try {
    return await command.run(rest, io);
  } catch (err) {
    if (err instanceof UsageError) {
      io.stderr(`evobot ${name}: ${err.message}\n`);
      return 2;
    }
    if (err && err.userFacing) {
      // Errors about the user's input (a program, an arena, a grammar) carry their own clear message.
      io.stderr(`evobot ${name}: ${err.message}\n`);
      return 1;
    }
    throw err;
  }
}

module.exports = { main, runCommand, usage, commandUsage };
