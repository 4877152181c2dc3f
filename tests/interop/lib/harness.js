// What both interop tests need around the frames: arguments, a work
// directory, the signing key, child processes with deadlines, and one way
// to fail. Waiting is on events (process exit, a datagram) with a timeout,
// never a sleep.
'use strict';

const { spawn } = require('child_process');
const crypto = require('crypto');
const fs = require('fs');
const path = require('path');

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}

// --name value pairs; every name in `required` must be there.
function parseArgs(argv, required) {
  const out = {};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (!a.startsWith('--') || i + 1 >= argv.length) fail(`bad argument '${a}' (want --name value)`);
    out[a.slice(2)] = argv[++i];
  }
  for (const name of required) if (!out[name]) fail(`missing --${name}`);
  return out;
}

function freshDir(dir) {
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  return dir;
}

// A fixed 32-byte key (the raw key-file format of proto/link/signing.hpp),
// so runs are repeatable; written to `file`.
function writeKey(file, passphrase = 'autochroma interop test key') {
  const key = crypto.createHash('sha256').update(passphrase).digest();
  fs.writeFileSync(file, key, { mode: 0o600 });
  return key;
}

// A child whose stdout and stderr are kept (and copied to files in `logDir`
// as `name`.out / .err). `exited` resolves with { code, signal }. With
// { stdin: true } its standard input is a pipe: writeLine() writes to it.
class Child {
  constructor(name, cmd, args, logDir, { stdin = false } = {}) {
    this.name = name;
    this.stdout = '';
    this.stderr = '';
    this.proc = spawn(cmd, args, { stdio: [stdin ? 'pipe' : 'ignore', 'pipe', 'pipe'] });
    if (stdin) this.proc.stdin.on('error', () => {});  // a child gone: its exit says why
    const out = fs.createWriteStream(path.join(logDir, `${name}.out`));
    const err = fs.createWriteStream(path.join(logDir, `${name}.err`));
    this.outputWaiters = [];
    this.proc.stdout.on('data', (d) => {
      this.stdout += d;
      out.write(d);
      for (const w of [...this.outputWaiters]) w.check();
    });
    this.proc.stderr.on('data', (d) => { this.stderr += d; err.write(d); });
    this.exited = new Promise((resolve) => {
      this.proc.on('error', (e) => resolve({ code: null, signal: null, error: e }));
      // 'close': the process ended and its pipes are drained.
      this.proc.on('close', (code, signal) => {
        out.end();
        err.end();
        resolve({ code, signal });
      });
    });
    this.done = false;
    this.exited.then(() => { this.done = true; });
  }

  // Resolves with the exit, or kills the child and rejects after timeoutMs.
  wait(timeoutMs) {
    let timer;
    const deadline = new Promise((_, reject) => {
      timer = setTimeout(() => {
        this.kill();
        reject(new Error(`${this.name} did not exit within ${timeoutMs} ms (killed); ` +
                         `stderr: ${this.stderr.trim().slice(-400)}`));
      }, timeoutMs);
    });
    return Promise.race([this.exited, deadline]).finally(() => clearTimeout(timer));
  }

  kill() {
    if (!this.done) this.proc.kill('SIGKILL');
  }

  writeLine(text) {
    this.proc.stdin.write(`${text}\n`);
  }

  // Asks the child to end (SIGTERM: a ground station writes its last lines).
  stop(signal = 'SIGTERM') {
    if (!this.done) this.proc.kill(signal);
  }

  // Resolves with what `find(stdout)` returns once it is not null: now, or
  // after more output. Rejects at timeoutMs or when the child exits first.
  waitForOutput(what, find, timeoutMs) {
    return new Promise((resolve, reject) => {
      const w = {};
      const finish = (f, v) => {
        clearTimeout(w.timer);
        this.outputWaiters.splice(this.outputWaiters.indexOf(w), 1);
        f(v);
      };
      w.check = () => {
        const found = find(this.stdout);
        if (found !== null && found !== undefined) finish(resolve, found);
      };
      w.timer = setTimeout(() => finish(reject, new Error(
        `${this.name}: no ${what} within ${timeoutMs} ms; stderr: ${this.stderr.trim().slice(-400)}`)), timeoutMs);
      this.outputWaiters.push(w);
      this.exited.then((e) => {
        if (this.outputWaiters.includes(w)) {
          w.check();
          if (this.outputWaiters.includes(w)) {
            finish(reject, new Error(`${this.name} exited (${e.code ?? e.signal}) before ${what}; ` +
                                     `stderr: ${this.stderr.trim().slice(-400)}`));
          }
        }
      });
      w.check();
    });
  }
}

// Runs to the end; rejects unless it exits 0 within timeoutMs.
async function runOk(name, cmd, args, logDir, timeoutMs) {
  const child = new Child(name, cmd, args, logDir);
  const exit = await child.wait(timeoutMs);
  if (exit.error) throw new Error(`${name}: cannot start ${cmd}: ${exit.error.message}`);
  if (exit.code !== 0) {
    throw new Error(`${name} exited with ${exit.code ?? exit.signal}: ${child.stderr.trim().slice(-600)}`);
  }
  return child;
}

module.exports = { fail, parseArgs, freshDir, writeKey, Child, runOk };
