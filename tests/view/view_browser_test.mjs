// The live view in a real browser: a `playmaker sim --view` (live) or `playmaker view LOG`
// (replay) process on loopback, its page in Debian's chromium (headless, driven by
// puppeteer-core from tools/view-test).
//   live:   the page loads with no console errors, draws robots that move, and shows the plays
//           and the score the process reports; the final state stays served after the match.
//   replay: of a log recorded here, the page pauses, seeks forward and back to a time and shows
//           that frame's plays, steps a frame, with no console errors.
// Each saves a screenshot (view_screenshot.png, replay_screenshot.png) in the build folder for a
// person to look at.
//
//   node view_browser_test.mjs live|replay PLAYMAKER TOOLS_VIEW_TEST_DIR OUT_DIR
//
// Exit 0: passed; 1: failed; 77: skipped (no chromium, or puppeteer-core not installed: run
// tools/setup).
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';

const [mode, playmaker, toolsDir, outDir] = process.argv.slice(2);
const kSkip = 77;

function skip(why) {
  console.log(`SKIP: ${why}`);
  process.exit(kSkip);
}

const chromium = [process.env.PLAYMAKER_CHROMIUM, '/usr/bin/chromium', '/usr/bin/chromium-browser']
  .find((p) => p && existsSync(p));
if (!chromium) skip('chromium is not installed (tools/setup installs it)');
let puppeteer;
try {
  puppeteer = createRequire(resolve(toolsDir, 'package.json'))('puppeteer-core');
} catch (e) {
  skip(`puppeteer-core is not installed in ${toolsDir} (tools/setup installs it): ${e.message}`);
}

const failures = [];
const testStart = Date.now();
function check(ok, what) {
  // Each line says when (seconds since the test began): a slow step on a loaded machine shows.
  const t = ((Date.now() - testStart) / 1000).toFixed(1).padStart(5);
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${t} s  ${what}`);
  if (!ok) failures.push(what);
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

// Waits for `predicate()` to be true, polling; false when `ms` pass first.
async function waitFor(predicate, ms, stepMs = 50) {
  const until = Date.now() + ms;
  while (Date.now() < until) {
    if (await predicate()) return true;
    await sleep(stepMs);
  }
  return false;
}

// A playmaker process whose output is collected; `exited` resolves when it ends.
function start(args) {
  const p = { stdout: '', stderr: '', exitCode: null };
  p.child = spawn(playmaker, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  p.child.stdout.on('data', (d) => { p.stdout += d; });
  p.child.stderr.on('data', (d) => { p.stderr += d; });
  p.exited = new Promise((resolve) => p.child.on('exit', (code, signal) => {
    p.exitCode = code === null ? `signal ${signal}` : code;
    resolve();
  }));
  return p;
}

let sim; // the process serving the view
// Whatever happens, the process does not outlive the test.
const guard = setTimeout(() => {
  console.log('FAIL the test ran over 90 s');
  if (sim) sim.child.kill('SIGKILL');
  process.exit(1);
}, 90_000);

async function openPage(browser, url, consoleErrors) {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()}`));
  await page.setViewport({ width: 1280, height: 800 });
  const loadStart = Date.now();
  await page.goto(url, { waitUntil: 'load' });
  const loadedMs = Date.now() - loadStart;
  check(await page.waitForFunction(() => window.playmakerView && window.playmakerView.drawnFrame > 0,
    { timeout: 10_000 }).then(() => true, () => false), 'the page draws a snapshot');
  console.log(`page loaded in ${loadedMs} ms, first frame drawn ${Date.now() - loadStart} ms after the request`);
  return page;
}

async function addressOf(p) {
  check(await waitFor(() => /view: http:\/\/\S+/.test(p.stderr) || p.exitCode !== null, 15_000),
    'the process prints the view\'s address');
  const url = (p.stderr.match(/view: (http:\/\/\S+)/) || [])[1];
  if (!url) throw new Error(`no address; stderr:\n${p.stderr}`);
  console.log(`view at ${url}`);
  return url;
}

async function live(browser, consoleErrors) {
  // 80 simulated seconds at 4x: twenty seconds of a live match (some of them halted by the
  // test's referee; a loaded machine slows the test, not the match: the steps need about five
  // seconds of it on a quiet one), then the final state until SIGINT.
  sim = start(['sim', '--view', '0', '--speed', '4', '--duration', '80', '--seed', '2']);
  const url = await addressOf(sim);
  const page = await openPage(browser, url, consoleErrors);

  // Two pictures of the canvas half a second apart (two simulated seconds): robots move.
  const grab = () => page.evaluate(() => {
    const c = document.getElementById('field');
    const data = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const snap = window.playmakerView.snapshot;
    window.__grabs = (window.__grabs || []).concat([data]);
    return { frame: snap.frame, robots: snap.robots.map((r) => [r.team, r.id, r.x, r.y]) };
  });
  // The header's text can wrap to another line and resize the canvas between the pictures:
  // then take the pair again.
  let a;
  let b;
  let changed = -1;
  for (let attempt = 0; attempt < 3 && changed < 0; ++attempt) {
    await page.evaluate(() => { window.__grabs = []; });
    a = await grab();
    if (attempt === 0) await page.screenshot({ path: join(outDir, 'view_screenshot.png') });
    await sleep(600);
    b = await grab();
    changed = await page.evaluate(() => {
      const [p, q] = window.__grabs;
      if (p.length !== q.length) return -1;
      let n = 0;
      for (let i = 0; i < p.length; i += 4) {
        if (p[i] !== q[i] || p[i + 1] !== q[i + 1] || p[i + 2] !== q[i + 2]) ++n;
      }
      return n;
    });
  }
  let moved = 0;
  for (const [team, id, x, y] of a.robots) {
    const r = b.robots.find((q) => q[0] === team && q[1] === id);
    if (r && Math.hypot(r[2] - x, r[3] - y) > 20) ++moved;
  }
  check(b.frame > a.frame, `new snapshots arrive (frame ${a.frame} then ${b.frame})`);
  check(moved > 0, `robots move between the two pictures (${moved} of ${a.robots.length} by > 2 cm)`);
  // A robot is ~25 px across at this size: more than the ball and its trail can change alone.
  check(changed > 1500, `the canvas changes between the two pictures (${changed} pixels)`);
  console.log(`screenshot: ${join(outDir, 'view_screenshot.png')}`);

  // Pausing the view freezes the picture while the match goes on; resuming jumps to live.
  await page.click('#live-pause');
  const frozen = await page.evaluate(() => window.playmakerView.snapshot.frame);
  await sleep(500);
  const paused = await page.evaluate(() => ({
    shown: window.playmakerView.snapshot.frame, latest: window.playmakerView.latest.frame }));
  check(paused.shown === frozen && paused.latest > frozen + 10,
    `a paused view keeps its picture while the match goes on (shows ${paused.shown}, live ${paused.latest})`);
  // A chip in the air (the snapshot's ball_height) is drawn larger (with a white rim): the paused
  // picture redrawn with the ball 0.3 m up has more of the ball's orange around it.
  const rim = await page.evaluate(async () => {
    const v = window.playmakerView;
    const c = document.getElementById('field');
    const nextFrames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
    const orange = () => {
      const s = v.snapshot;
      const tf = v.tf;
      if (!s.ball || !tf) return -1;
      const px = Math.round(tf.cx + tf.scale * s.ball[0]);
      const py = Math.round(tf.cy - tf.scale * s.ball[1]);
      const d = c.getContext('2d').getImageData(px - 20, py - 20, 41, 41).data;
      let n = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (d[i] > 235 && Math.abs(d[i + 1] - 140) < 15 && d[i + 2] < 30) ++n;  // #ff8c00
      }
      return n;
    };
    const original = v.snapshot;
    await nextFrames();
    const before = orange();
    v.snapshot = { ...original, frame: original.frame + 1000000, ball_height: 300 };
    await nextFrames();
    const after = orange();
    v.snapshot = { ...original, frame: original.frame + 1000001 };
    await nextFrames();
    v.snapshot = original;
    return { before, after };
  });
  check(rim.before >= 0 && rim.after > rim.before,
    `a ball in the air is drawn larger (${rim.before} then ${rim.after} of its pixels)`);
  await page.click('#live-pause');
  check(await waitFor(() => page.evaluate(() => window.playmakerView.snapshot.frame >= window.playmakerView.latest.frame), 2000),
    'resume shows the live match again');

  // The referee's buttons: HALT reaches the simulator (its snapshot.json says so, and the page).
  const processCommand = async () => (await (await fetch(new URL('snapshot.json', url))).json()).referee.command;
  await page.click('#referee-bar button[data-command="HALT"]');
  check(await waitFor(async () => (await processCommand()) === 'HALT', 5000),
    `the halt button halts the simulator (${await processCommand()})`);
  check(await page.waitForFunction(() => document.getElementById('referee').textContent.startsWith('HALT'),
    { timeout: 5000 }).then(() => true, () => false), 'the page shows the HALT');

  // In HALT nobody moves: once the ball has come to rest the mouse grabs it where it is drawn.
  const ballAt = () => page.evaluate(() => window.playmakerView.latest.ball);
  check(await waitFor(async () => {
    const p = await ballAt();
    await sleep(150);
    const q = await ballAt();
    return p && q && p[0] === q[0] && p[1] === q[1];
  }, 10_000, 0), 'the ball comes to rest in HALT');
  // Dragging the ball with the mouse places it there in the simulator: a snapshot the process
  // sends after the mouse is let go shows it there. The place is one away from every robot
  // (a ball put against a robot is pushed off the spot).
  const target = await page.evaluate(() => {
    const s = window.playmakerView.latest;
    let best = [0, 0];
    let bestGap = -1;
    for (let x = -1000; x <= 1000; x += 250) {
      for (let y = -800; y <= 800; y += 200) {
        const gap = Math.min(...s.robots.map((r) => Math.hypot(r.x - x, r.y - y)),
          Math.hypot(s.ball[0] - x, s.ball[1] - y));
        if (gap > bestGap) { best = [x, y]; bestGap = gap; }
      }
    }
    return best;
  });
  await page.evaluate((t) => {
    window.__placedAt = null;
    window.playmakerView.onSnapshot = (s) => {
      if (s.ball && Math.hypot(s.ball[0] - t[0], s.ball[1] - t[1]) < 30) window.__placedAt = s.frame;
    };
  }, target);
  const px = await page.evaluate((t) => {
    const v = window.playmakerView;
    const r = document.getElementById('field').getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const at = (p) => [r.left + (v.tf.cx + p[0] * v.tf.scale) / dpr, r.top + (v.tf.cy - p[1] * v.tf.scale) / dpr];
    return { from: at(v.snapshot.ball), to: at(t) };
  }, target);
  await page.mouse.move(px.from[0], px.from[1]);
  await page.mouse.down();
  check(await page.evaluate(() => window.playmakerView.dragging !== null), 'the mouse grabs the ball');
  await page.mouse.move(px.to[0], px.to[1], { steps: 8 });
  await page.mouse.up();
  check(await waitFor(() => page.evaluate(() => window.__placedAt !== null), 5000),
    `dragging the ball puts it at (${target}) in the simulator`);
  await page.evaluate(() => { window.playmakerView.onSnapshot = null; });

  // A click on a robot shows its full state.
  const robotPx = await page.evaluate(() => {
    const v = window.playmakerView;
    const r = document.getElementById('field').getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const robot = v.snapshot.robots.find((q) => q.team === 'blue');
    return { team: robot.team, id: robot.id, x: r.left + (v.tf.cx + robot.x * v.tf.scale) / dpr,
      y: r.top + (v.tf.cy - robot.y * v.tf.scale) / dpr };
  });
  await page.mouse.click(robotPx.x, robotPx.y);
  const detail = await page.waitForFunction(() => {
    const rows = [...document.querySelectorAll('#robot-detail tr')].map((tr) => tr.textContent);
    return rows.some((t) => t.startsWith('command')) && rows.some((t) => t.startsWith('velocity')) ? rows : null;
  }, { timeout: 5000 }).then((h) => h.jsonValue(), () => null);
  check(detail !== null && (await page.$eval('#robot-title', (e) => e.textContent)).startsWith(`blue ${robotPx.id}`),
    `clicking blue ${robotPx.id} shows its state (${detail ? detail.join(' | ') : 'nothing'})`);

  // A command the process refuses comes back as an error the page shows, and changes nothing.
  await page.evaluate(() => window.playmakerView.send({ cmd: 'referee', command: 'NOT_A_COMMAND' }));
  check(await page.waitForFunction(() => document.getElementById('notice').textContent.includes('NOT_A_COMMAND'),
    { timeout: 5000 }).then(() => true, () => false), 'a refused command is reported on the page');
  check((await processCommand()) === 'HALT', 'and the game state stays');

  // FORCE_START hands the game back.
  await page.click('#referee-bar button[data-command="FORCE_START"]');
  check(await waitFor(async () => (await processCommand()) === 'FORCE_START', 5000),
    'the force start button restarts the game in the simulator');

  // The weights chart and the timing line.
  const extras = await page.evaluate(() => ({
    points: window.playmakerView.weightHistory.blue.length,
    chart: !document.getElementById('weights-blue').parentElement.hidden,
    age: document.getElementById('vision-age').textContent,
    step: document.getElementById('step-blue').textContent,
  }));
  check(extras.points > 0 && extras.chart, `the play weights are charted (${extras.points} points)`);
  check(/vision age blue \d+ ms/.test(extras.age), `the vision age is shown (${extras.age})`);
  check(/ s$/.test(extras.step), `the play's run time is shown (${extras.step})`);

  // The live header shows the play of the snapshot it drew (both teams).
  const live = await page.evaluate(() => ({
    blue: document.getElementById('play-blue').textContent,
    yellow: document.getElementById('play-yellow').textContent,
    snap: window.playmakerView.snapshot.teams.map((t) => [t.color, t.play]),
  }));
  check(live.snap.every(([c, p]) => live[c] === (p || '(none)')),
    `the header shows the current plays (${live.blue}, ${live.yellow})`);

  // The match ends: the process prints its report and the page shows the final state, which
  // stays served.
  check(await waitFor(() => /^Score: blue \d+ - \d+ yellow/m.test(sim.stdout), 40_000),
    'the match ends and the process prints its score');
  const [, blueGoals, yellowGoals] = sim.stdout.match(/^Score: blue (\d+) - (\d+) yellow/m);
  check(await page.waitForFunction(() => !document.getElementById('match-over').hidden,
    { timeout: 5_000 }).then(() => true, () => false), 'the page says the match is over');
  const final = await (await fetch(new URL('snapshot.json', url))).json();
  const shown = await page.evaluate(() => ({
    blue: document.getElementById('score-blue').textContent,
    yellow: document.getElementById('score-yellow').textContent,
    playBlue: document.getElementById('play-blue').textContent,
    playYellow: document.getElementById('play-yellow').textContent,
  }));
  check(shown.blue === blueGoals && shown.yellow === yellowGoals,
    `the page shows the score the process printed (${shown.blue}-${shown.yellow}, printed ${blueGoals}-${yellowGoals})`);
  check(String(final.score.blue) === blueGoals && String(final.score.yellow) === yellowGoals,
    'the final snapshot has that score');
  const finalPlay = (c) => final.teams.find((t) => t.color === c).play || '(none)';
  check(shown.playBlue === finalPlay('blue') && shown.playYellow === finalPlay('yellow'),
    `the page shows the final plays (${shown.playBlue}, ${shown.playYellow})`);
  check(final.match_over === true, 'the final snapshot is marked match_over');
  check(sim.exitCode === null, 'the process keeps serving after the match');
  await page.evaluate(() => window.playmakerView.send({ cmd: 'referee', command: 'FORCE_START' }));
  check(await page.waitForFunction(() => document.getElementById('notice').textContent.includes('the match is over'),
    { timeout: 5000 }).then(() => true, () => false), 'a command after the match is refused: the match is over');
}

async function replay(browser, consoleErrors) {
  // A log of 20 simulated seconds, recorded as fast as the simulator runs.
  const log = join(outDir, 'view_replay_test.log.gz');
  const rec = start(['sim', '--seed', '2', '--duration', '20', '--log', log]);
  await Promise.race([rec.exited, sleep(30_000)]);
  check(rec.exitCode === 0, `the match is recorded (${rec.exitCode})`);
  sim = start(['view', log, '0']);
  const url = await addressOf(sim);
  const page = await openPage(browser, url, consoleErrors);
  check(await page.$eval('#replay', (e) => !e.hidden), 'the replay controls show');
  const timeline = await (await fetch(new URL('timeline.json', url))).json();
  check(timeline.duration_s > 19 && timeline.marks.length > 0,
    `the timeline covers the log (${timeline.duration_s} s, ${timeline.marks.length} marks)`);
  const state = () => page.evaluate(() => {
    const s = window.playmakerView.snapshot;
    return {
      t: s.t_s, playing: s.replay.playing, frame: s.frame,
      plays: Object.fromEntries(s.teams.map((t) => [t.color, t.play || '(none)'])),
      shown: { blue: document.getElementById('play-blue').textContent,
        yellow: document.getElementById('play-yellow').textContent },
      time: document.getElementById('replay-time').textContent,
    };
  });
  // The plays at `t` by the timeline: each team's last change at or before it.
  const playsAt = (t) => {
    const out = { blue: '(none)', yellow: '(none)' };
    for (const m of timeline.marks) if (m.play && m.t_s <= t) out[m.team] = m.play;
    return out;
  };
  // A time away from every play change (a sampled timeline is exact only between them).
  const quietNear = (t0) => {
    for (let t = t0; t < timeline.duration_s - 1; t += 0.25) {
      if (timeline.marks.every((m) => !m.play || Math.abs(m.t_s - t) > 0.5)) return t;
    }
    return t0;
  };

  await page.click('#replay-toggle');
  check(await waitFor(async () => !(await state()).playing, 3000), 'pause stops the clock');
  for (const target of [quietNear(12), quietNear(3)]) {
    // As a person drags the seek bar: its value, then an input event.
    await page.$eval('#replay-seek', (e, t) => {
      e.value = String(t);
      e.dispatchEvent(new Event('input', { bubbles: true }));
      e.dispatchEvent(new Event('change', { bubbles: true }));
    }, target);
    const ok = await waitFor(async () => Math.abs((await state()).t - target) < 0.02, 5000);
    const st = await state();
    check(ok, `seeking to ${target.toFixed(2)} s shows that time (${st.t}, "${st.time}")`);
    const want = playsAt(target);
    check(st.shown.blue === want.blue && st.shown.yellow === want.yellow &&
      st.plays.blue === want.blue, `at ${target.toFixed(2)} s the page shows that frame's plays ` +
      `(${st.shown.blue}, ${st.shown.yellow}; the timeline says ${want.blue}, ${want.yellow})`);
    const server = await (await fetch(new URL('snapshot.json', url))).json();
    check(Math.abs(server.t_s - target) < 0.02 && !server.replay.playing,
      `the process stands at ${target.toFixed(2)} s, paused (${server.t_s})`);
  }
  const before = (await state()).t;
  await page.click('#replay-forward');
  check(await waitFor(async () => Math.abs((await state()).t - (before + 1 / 60)) < 0.005, 3000),
    `a step moves one frame (${before} then ${(await state()).t})`);
  await page.screenshot({ path: join(outDir, 'replay_screenshot.png') });
  console.log(`screenshot: ${join(outDir, 'replay_screenshot.png')}`);
  await page.click('#replay-toggle');
  const t0 = (await state()).t;
  check(await waitFor(async () => (await state()).t > t0 + 0.3, 3000), 'play moves the clock on');
}

let browser;
try {
  browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    // Root in a container: chromium's sandbox needs user namespaces it may not have.
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run'],
  });
  const consoleErrors = [];
  if (mode === 'live') {
    await live(browser, consoleErrors);
  } else if (mode === 'replay') {
    await replay(browser, consoleErrors);
  } else {
    throw new Error(`unknown mode ${mode}: live or replay`);
  }
  check(consoleErrors.length === 0, `no console errors${consoleErrors.length ? ': ' + consoleErrors.join('; ') : ''}`);
} catch (e) {
  check(false, `unexpected: ${e.stack || e}`);
} finally {
  // Stopped while the page is still connected: shutdown is prompt (civetweb's stop used to take
  // 2 s; loosely timed, from outside).
  if (sim) {
    const stopAt = Date.now();
    if (sim.exitCode === null) sim.child.kill('SIGINT');
    await Promise.race([sim.exited, sleep(10_000)]);
    const stopMs = Date.now() - stopAt;
    check(sim.exitCode === 0, `SIGINT stops the process with exit code 0 (${sim.exitCode})`);
    check(stopMs < 1000, `it exits within 1 s of SIGINT with a page open (${stopMs} ms)`);
    if (sim.exitCode === null) sim.child.kill('SIGKILL');
  }
  if (browser) await browser.close();
  clearTimeout(guard);
}
if (failures.length > 0 && sim) {
  console.log(`stderr of the process:\n${sim.stderr}`);
}
console.log(`${failures.length === 0 ? 'passed' : `${failures.length} failed`}`);
process.exit(failures.length === 0 ? 0 : 1);
