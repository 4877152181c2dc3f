#!/usr/bin/env node
// node-mavlink as a third-party tool behind `autochroma-gs --forward` (issue
// 29, item 3): as QGroundControl or MAVProxy would be, with its own system id.
//
//   robot (autochroma run --sysid 1 --realtime, signing with --key-file)
//     -> tap (this script: two UDP sockets copying both directions)
//     -> autochroma-gs udp-listen://127.0.0.1:0 --forward udp://127.0.0.1:P2 --headless --stdin
//     -> node-mavlink on P2, system 240
//
// node-mavlink must receive the robot's frames through the forward byte for
// byte (the tap saw what the robot sent): every CRC good, the signed ones
// verified with the key, and our parser (interop_frame_dump) reading the same
// bytes as node-mavlink does. Then it talks to the robot through the ground
// station: HEARTBEAT, PARAM_REQUEST_LIST (every PARAM_VALUE comes back), and
// signed COMMAND_LONGs pause, resume and abort, each ACKed to system 240
// (signed) and acted on (HEARTBEAT custom_mode); what it sent reaches the
// robot unchanged. The ground station keeps one vehicle (node-mavlink is not
// one), sees the ACKs as that vehicle's state, and ends with a ROUTER line
// whose counts must match what crossed the tap and the forward. Its headless
// output does not say which ACKs it takes for its own, so it is given a pause
// of its own (on --stdin) that the tap holds back: that command must stay
// unanswered, tried to the end, while the robot ACKs node-mavlink's pause and
// resume (the same command id) to 240.
//
//   node forward_test.js --firmware autochroma --gs autochroma-gs
//        --dump interop_frame_dump --world worlds/lab.textproto --work DIR
'use strict';

const EventEmitter = require('events');
const path = require('path');
const frames = require('./lib/frames');
const { fail, parseArgs, freshDir, writeKey, Child } = require('./lib/harness');
const {
  STATE_PAUSED, STATE_ABORTED, CMD_PAUSE_RESUME, CMD_ABORT, MAV_RESULT_ACCEPTED, bindUdp,
  GroundStation, heartbeat, command, isAck, isHeartbeat, requestAllParams, compareCapture,
  captureProblems, splitPackets,
} = require('./lib/ground_station');

const ROBOT_SYSID = 1;
const TOOL_SYSID = 240;  // node-mavlink, the third-party tool
const TOOL_COMPID = 190;  // MAV_COMP_ID_MISSIONPLANNER
const GS_SYSID = 255;  // autochroma-gs's default --sysid

// The ground station's JSON lines (--headless), parsed.
function jsonLines(text) {
  return text.split('\n').filter((l) => l.startsWith('{')).map((l) => JSON.parse(l));
}

// Copies datagrams both ways between the robot (who sends to `port` first)
// and the ground station at gsPort, keeping each direction's bytes; except
// the ground station's own COMMAND_LONGs, which it holds back (`held`): the
// ground station's command then stays unanswered and is tried again, until
// it takes some ACK for its answer or gives up.
const MSG_COMMAND_LONG = 76;
const GS_TRIES = 4;  // groundstation/command_sender.hpp: CommandConfig.max_attempts

class Tap extends EventEmitter {
  static async start(gsPort) {
    const tap = new Tap();
    tap.robotSide = await bindUdp();
    tap.gsSide = await bindUdp();
    tap.port = tap.robotSide.address().port;
    tap.robotSide.on('message', (msg, rinfo) => {
      tap.robot = rinfo;
      tap.up.push(Buffer.from(msg));
      tap.gsSide.send(msg, gsPort, '127.0.0.1');
    });
    tap.gsSide.on('message', (msg) => {
      // The ground station sends one frame a datagram (MAVLink 2: sysid at 5, msgid at 7..9).
      if (msg[0] === 0xfd && msg[5] === GS_SYSID && msg.readUIntLE(7, 3) === MSG_COMMAND_LONG) {
        tap.held.push(Buffer.from(msg));
        tap.emit('held');
        return;
      }
      tap.down.push(Buffer.from(msg));
      if (tap.robot) tap.robotSide.send(msg, tap.robot.port, tap.robot.address);
    });
    return tap;
  }

  constructor() {
    super();
    this.up = [];
    this.down = [];
    this.held = [];
    this.robot = null;
  }

  // Resolves once cond() holds: now, or after a held frame.
  until(what, cond, timeoutMs) {
    return new Promise((resolve, reject) => {
      const check = () => {
        if (!cond()) return;
        clearTimeout(timer);
        this.off('held', check);
        resolve();
      };
      const timer = setTimeout(() => {
        this.off('held', check);
        reject(new Error(`timed out after ${timeoutMs} ms waiting for ${what}`));
      }, timeoutMs);
      this.on('held', check);
      check();
    });
  }

  close() {
    this.robotSide.close();
    this.gsSide.close();
  }
}

async function conversation(tool, gs, tap) {
  const steps = [];
  const step = (text) => { steps.push(text); console.log(`ok: ${text}`); };
  const first = await tool.expect('a HEARTBEAT of the robot through the forward',
                                  isHeartbeat(() => true), 20000);
  if (first.sysid !== ROBOT_SYSID) throw new Error(`a HEARTBEAT from system ${first.sysid}, not the robot`);
  const target = { sysid: first.sysid, compid: first.compid };
  step(`the robot's HEARTBEAT came through the forward (system ${first.sysid}, component ${first.compid})`);

  tool.send(heartbeat());
  const params = await requestAllParams(tool, target);
  if (!params.has('PLAN_W_DIST')) throw new Error(`no PLAN_W_DIST among the ${params.size} parameters`);
  step(`PARAM_REQUEST_LIST through the ground station: all ${params.size} PARAM_VALUEs came back`);

  // The ground station's own pause, held back by the tap: pending while the
  // robot ACKs node-mavlink's pause and resume (the same command id).
  gs.writeLine(`${ROBOT_SYSID} pause`);
  await gs.waitForOutput('ORDER_SENT', (s) => (/"msg":"ORDER_SENT"/.test(s) ? true : null), 5000);
  await tap.until('the ground station\'s own pause', () => tap.held.length >= 1, 5000);

  const acked = async (what, cmd, param1, state) => {
    const ack = tool.expect(`COMMAND_ACK for ${what}`, (r) => isAck(cmd)(r) && r.sysid === ROBOT_SYSID);
    const hb = tool.expect(`HEARTBEAT custom_mode after ${what}`, isHeartbeat(state));
    tool.send(command(target, cmd, param1), { signed: true });
    const a = await ack;
    const f = a.fields;
    if (f.result !== MAV_RESULT_ACCEPTED) throw new Error(`${what}: ${JSON.stringify(f)}`);
    if (f.target_system !== TOOL_SYSID || f.target_component !== TOOL_COMPID) {
      throw new Error(`the ACK for ${what} is addressed to ${f.target_system}/${f.target_component}`);
    }
    if (!a.signed || !a.sig_ok) throw new Error(`the ACK for ${what} is not signed with our key`);
    await hb;
    step(`signed COMMAND_LONG ${what}: ACK ACCEPTED to ${TOOL_SYSID}/${TOOL_COMPID}, signed, acted on`);
  };
  await acked('pause', CMD_PAUSE_RESUME, 0, (f) => f.custom_mode === STATE_PAUSED);
  await acked('resume', CMD_PAUSE_RESUME, 1, (f) => f.custom_mode !== STATE_PAUSED);
  await acked('abort', CMD_ABORT, 0, (f) => f.custom_mode === STATE_ABORTED);
  // Had it taken an ACK to 240 for its own, it would stop trying.
  await tap.until(`all ${GS_TRIES} tries of the ground station's own pause`,
                  () => tap.held.length >= GS_TRIES, 5000)
    .catch((e) => { throw new Error(`${e.message} (${tap.held.length} came): it took an ACK to ${TOOL_SYSID} for its own`); });
  step(`the ground station's own pause, unanswered, was tried ${tap.held.length} times: ` +
       `the ACKs to ${TOOL_SYSID} were not taken for its own`);
  return steps;
}

const hex = (packets) => packets.map((p) => p.buffer.toString('hex'));

// Frames of `packets` equal, in order, to `want` (hex strings): the index
// of the first difference, or -1.
function firstDifference(got, want) {
  const n = Math.max(got.length, want.length);
  for (let i = 0; i < n; i++) if (got[i] !== want[i]) return i;
  return -1;
}

async function main() {
  const args = parseArgs(process.argv.slice(2), ['firmware', 'gs', 'dump', 'world', 'work']);
  const work = freshDir(args.work);
  const out = path.join(work, 'out');
  const keyFile = path.join(work, 'key.bin');
  const key = writeKey(keyFile);
  const started = Date.now();

  const toolSocket = await bindUdp();
  const tool = new GroundStation(toolSocket, key, { sysid: TOOL_SYSID, compid: TOOL_COMPID });
  const children = [];
  let tapped = { close() {} };
  const stopAll = async () => {
    for (const c of children) c.kill();
    await Promise.all(children.map((c) => c.exited));
    tapped.close();
    toolSocket.close();
  };

  let steps;
  let gs;
  let fw;
  try {
    gs = new Child('gs', args.gs, ['udp-listen://127.0.0.1:0', '--forward',
                                   `udp://127.0.0.1:${toolSocket.address().port}`, '--headless', '--stdin'],
                   work, { stdin: true });
    children.push(gs);
    const gsPort = await gs.waitForOutput('LINK line of the robots\' port', (s) => {
      const m = /^\{"msg":"LINK"[^\n]*"port":(\d+)/m.exec(s);
      return m ? Number(m[1]) : null;
    }, 10000);
    tapped = await Tap.start(gsPort);
    fw = new Child('firmware', args.firmware,
                   ['run', '--world', args.world, '--seed', '1', '--skip-localization', '--realtime',
                    '--max-time', '60', '--out', out, '--sysid', String(ROBOT_SYSID),
                    '--telemetry', `udp://127.0.0.1:${tapped.port}`, '--key-file', keyFile], work);
    children.push(fw);
    fw.exited.then((e) => tool.abandon(`the firmware exited (${e.code ?? e.signal})`));
    gs.exited.then((e) => tool.abandon(`the ground station exited (${e.code ?? e.signal})`));
    steps = await conversation(tool, gs, tapped);
    // Aborted: the run ends by itself.
    const exit = await fw.wait(20000);
    if (exit.code !== 0) throw new Error(`the firmware exited with ${exit.code ?? exit.signal}`);
    // Every frame the robot sent must come through before the ground station
    // is stopped (it relays what it has read; SIGTERM ends its loop).
    const robotFrames = (await splitPackets(tapped.up)).length;
    const through = () => tool.decoder.records.filter((r) => r.sysid === ROBOT_SYSID).length;
    await tool.until(`all ${robotFrames} robot frames through the forward`, () => through() >= robotFrames, 5000)
      .catch((e) => { throw new Error(`${e.message} (${through()} came)`); });
    gs.stop();
    const gsExit = await gs.wait(10000);
    if (gsExit.code !== 0) throw new Error(`the ground station exited with ${gsExit.code ?? gsExit.signal}`);
  } catch (e) {
    await stopAll();
    fail(`${e.message}\nfirmware stderr: ${fw ? fw.stderr.trim().slice(-600) : ''}\n` +
         `gs stderr: ${gs ? gs.stderr.trim().slice(-600) : ''}`);
  }
  await tool.decoder.finish();
  await stopAll();
  const wallMs = Date.now() - started;

  const problems = [];
  // 1. What came through the forward is what the robot sent, byte for byte.
  const robotSent = hex(await splitPackets(tapped.up));
  const forwardPackets = await splitPackets(tool.rx);
  const received = hex(forwardPackets.filter((p) => p.header.sysid === ROBOT_SYSID));
  const others = forwardPackets.filter((p) => p.header.sysid !== ROBOT_SYSID);
  const d = firstDifference(received, robotSent);
  if (d >= 0) {
    problems.push(`robot frames through the forward differ from what the robot sent at frame ${d} ` +
                  `(${received.length} received, ${robotSent.length} sent)`);
  }
  if (robotSent.length === 0) problems.push('the robot sent no frame');
  // What node-mavlink sent reached the robot unchanged, and nothing of ours came back.
  const toRobot = (await splitPackets(tapped.down)).filter((p) => p.header.sysid === TOOL_SYSID);
  const sentByTool = hex(await splitPackets(tool.tx));
  const d2 = firstDifference(hex(toRobot), sentByTool);
  if (d2 >= 0) {
    problems.push(`node-mavlink's frames reached the robot changed or not at all at frame ${d2} ` +
                  `(${toRobot.length} of ${sentByTool.length})`);
  }
  if (others.length > 0) {
    problems.push(`node-mavlink got ${others.length} frames not the robot's (its own back, or the ground ` +
                  'station\'s commands to the robot)');
  }
  if (tapped.held.length !== GS_TRIES) {
    problems.push(`the ground station tried its own pause ${tapped.held.length} times, not ${GS_TRIES}`);
  }

  // Our parser and node-mavlink on the bytes received through the forward.
  const rx = await compareCapture('forwarded', Buffer.concat(tool.rx), tool.decoder.records, args, keyFile, work);
  problems.push(...captureProblems(rx));
  const live = tool.decoder.stats();
  if (live.crc_errors > 0 || live.unknown > 0) problems.push(`node-mavlink live: ${JSON.stringify(live)}`);

  // 2. The ground station: one vehicle; the ACKs to 240 seen as its state, not as its own.
  const lines = jsonLines(gs.stdout);
  const router = lines.find((l) => l.msg === 'ROUTER');
  const finals = lines.filter((l) => l.msg === 'FINAL_STATE');
  const gsAcks = lines.filter((l) => l.msg === 'COMMAND_ACK');
  if (!router) problems.push('the ground station wrote no ROUTER line');
  if (finals.length !== 1 || finals[0].sysid !== ROBOT_SYSID) {
    problems.push(`the ground station should know vehicle ${ROBOT_SYSID} alone: ` +
                  `${JSON.stringify(finals.map((f) => f.sysid))}`);
  }
  if (gsAcks.length !== 3 || gsAcks.some((a) => a.sysid !== ROBOT_SYSID)) {
    problems.push(`the ground station should show the robot's 3 ACKs: ${JSON.stringify(gsAcks)}`);
  }
  const orders = lines.filter((l) => /^ORDER_/.test(l.msg));
  if (orders.length !== 1 || orders[0].msg !== 'ORDER_SENT') {
    problems.push(`the ground station should have sent one order: ${JSON.stringify(orders)}`);
  }
  let figures = '';
  if (router) {
    const fwd = router.endpoints.find((e) => e.forward);
    const robotSide = router.endpoints.find((e) => !e.forward && e.frames_in > 0);
    figures = `ground station ROUTER routed ${router.routed}, forwarded ${router.forwarded}, ` +
              `duplicates ${router.duplicates}, unknown targets ${router.unknown_target}; ` +
              `forward endpoint in ${fwd && fwd.frames_in} out ${fwd && fwd.frames_out}; ` +
              `robot endpoint in ${robotSide && robotSide.frames_in} out ${robotSide && robotSide.frames_out}`;
    console.log(figures);
    if (!fwd || fwd.frames_out !== forwardPackets.length) {
      problems.push(`the forward endpoint sent ${fwd && fwd.frames_out} frames, node-mavlink received ` +
                    `${forwardPackets.length}`);
    }
    if (!fwd || fwd.frames_in !== sentByTool.length) {
      problems.push(`the forward endpoint took ${fwd && fwd.frames_in} frames, node-mavlink sent ${sentByTool.length}`);
    }
    if (!robotSide || robotSide.frames_out !== tapped.down.length + tapped.held.length) {
      problems.push(`the robot endpoint sent ${robotSide && robotSide.frames_out} frames, the tap got ` +
                    `${tapped.down.length + tapped.held.length}`);
    }
    if (!robotSide || robotSide.frames_in !== robotSent.length) {
      problems.push(`the robot endpoint took ${robotSide && robotSide.frames_in} frames, the robot sent ${robotSent.length}`);
    }
    if (router.duplicates !== 0) problems.push(`duplicates on a tree of links: ${router.duplicates}`);
  }
  console.log(`node-mavlink received ${forwardPackets.length} frames through the forward ` +
              `(${received.length} the robot's, all of the ${robotSent.length} it sent; ` +
              `${others.length} from others: ${JSON.stringify(frames.countBy(others.map((p) => ({ s: p.header.sysid })), 's'))}); ` +
              `it sent ${sentByTool.length}, ${toRobot.length} reached the robot; disagreements ${rx.disagreements}`);
  console.log(`run: ${wallMs} ms from start to the end of every process`);
  if (problems.length > 0) fail(problems.join('\n'));
  console.log(`PASS: ${steps.length} steps through autochroma-gs --forward; node-mavlink and the robot ` +
              'exchanged frames byte for byte');
}

main().catch((e) => fail(e.stack || e.message));
