#!/usr/bin/env node
// A sim run's .tlog, decoded by node-mavlink and by our parser, frame by
// frame (issue 29, item 1).
//
// `autochroma run` on the lab streams its telemetry into a .tlog
// (--telemetry file:RUN.tlog, signed with --key-file); interop_frame_dump
// writes every frame our parser accepts; node-mavlink's tlog splitter and
// parser read the same file. The test fails unless both find the same
// frames, more than none, every one with a good CRC (node-mavlink counts
// none bad or unknown) and, where signed, a good signature, with equal
// headers, signatures, times and fields.
//
//   node tlog_decode_test.js --firmware autochroma --dump interop_frame_dump
//        --world worlds/lab.textproto --work DIR [--max-time S]
'use strict';

const fs = require('fs');
const path = require('path');
const frames = require('./lib/frames');
const { fail, parseArgs, freshDir, writeKey, runOk } = require('./lib/harness');

async function main() {
  const args = parseArgs(process.argv.slice(2), ['firmware', 'dump', 'world', 'work']);
  const work = freshDir(args.work);
  const keyFile = path.join(work, 'key.bin');
  const key = writeKey(keyFile);
  const tlog = path.join(work, 'run.tlog');

  const started = Date.now();
  const fwArgs = ['run', '--world', args.world, '--seed', '1', '--skip-localization',
                  '--out', path.join(work, 'out'), '--telemetry', `file:${tlog}`,
                  '--key-file', keyFile];
  if (args['max-time']) fwArgs.push('--max-time', args['max-time']);
  const fw = await runOk('firmware', args.firmware, fwArgs, work, 120000);
  const runMs = Date.now() - started;

  const dump = await runOk('dump', args.dump, ['--key-file', keyFile, tlog], work, 60000);
  const ours = frames.parseDump(dump.stdout, 'interop_frame_dump');
  const theirs = await frames.decodeTlog(fs.readFileSync(tlog), key);

  frames.checkTheCheckBites(ours.records);
  const diffs = frames.compareRecords(ours.records, theirs.records);
  const bad = frames.disagreements(diffs);
  const signed = theirs.records.filter((r) => r.signed);
  const badSigs = signed.filter((r) => !r.sig_ok).length;
  const finished = /Done/.test(fw.stdout);
  console.log(`tlog: ${tlog} (${fs.statSync(tlog).size} B), run ${runMs} ms, ` +
              `reached Done: ${finished}`);
  console.log(`frames: ours ${ours.records.length}, node-mavlink ${theirs.records.length} ` +
              `(signed ${signed.length}, node-mavlink bad signatures ${badSigs})`);
  console.log(`by message: ${JSON.stringify(frames.countBy(theirs.records, 'name'))}`);
  console.log(`node-mavlink splitter: ${JSON.stringify(theirs.stats)}; ours: ${JSON.stringify(ours.summary)}`);
  console.log(`disagreements: ${bad} frame(s)`);

  const problems = [];
  if (ours.records.length === 0) problems.push('our parser found no frame in the tlog');
  if (ours.records.length !== theirs.records.length) problems.push('frame counts differ');
  if (bad > 0) problems.push(`${bad} frame(s) disagree:\n${frames.describeDiffs(diffs)}`);
  if (theirs.stats.crc_errors > 0 || theirs.stats.unknown > 0) {
    problems.push(`node-mavlink found ${theirs.stats.crc_errors} CRC error(s) and ` +
                  `${theirs.stats.unknown} unknown id(s)`);
  }
  if (ours.summary.crc_errors > 0 || ours.summary.skipped_records > 0 ||
      ours.summary.signature_failures > 0) {
    problems.push(`our parser refused frames: ${JSON.stringify(ours.summary)}`);
  }
  if (badSigs > 0) problems.push(`node-mavlink finds ${badSigs} bad signature(s)`);
  if (!finished) problems.push('the run did not reach Done (a full lab run is wanted)');
  if (problems.length > 0) fail(problems.join('\n'));
  console.log('PASS: node-mavlink decodes the run\'s tlog exactly as we do');
}

main().catch((e) => fail(e.stack || e.message));
