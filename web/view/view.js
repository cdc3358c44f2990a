// The live view's page: one WebSocket (/ws) that brings the newest snapshot (README.md beside
// this file), drawn on the canvas at the display's rate. Plain JS, no build step.
'use strict';

const kColors = { blue: '#2f6fe4', yellow: '#e8c51a' };
const kTrailFrames = 30; // the ball's trail: its last positions, one per snapshot received
const kMarginMm = 150; // floor drawn around the walls

const view = {
  snapshot: null, // the newest snapshot
  trail: [], // the ball's recent positions, [x, y] in mm, newest last
  received: 0, // snapshots received since the page loaded
  drawnFrame: -1, // the snapshot frame last drawn
  socket: null,
  timeline: null, // a replay's goals and play changes (/timeline.json), once fetched
  seeking: false, // the user drags the seek bar: the server's time does not move it
  tf: null, // the last drawing's transform, for the mouse
  dragging: null, // a live match: what the mouse moves ({kind: 'ball'} or {kind: 'robot', ...})
  dragMoved: false, // the mouse moved while dragging (a click without moving selects)
  lastDragSent: 0,
  paused: false, // a live match: the picture is frozen while the match goes on
  latest: null, // the newest snapshot received, shown or not
  selected: null, // the robot clicked ({team, id}), shown in the robot panel
  hovered: null, // the robot under the mouse
  placing: null, // a placement button pressed: the next click on the field is its target
  lastReply: null, // the last reply of the process to a message (an error)
  weightHistory: { blue: [], yellow: [] }, // [{t, w: [weights]}], one entry per change
  weightPlays: { blue: [], yellow: [] }, // the plays of each team's weights, in order
};
const kMaxWeightPoints = 4000;
const kPalette = ['#ff8c00', '#58a6ff', '#3fb950', '#f778ba', '#d2a8ff', '#ffa657', '#79c0ff',
  '#56d364', '#ff7b72', '#e3b341', '#a5d6ff', '#bc8cff'];
// A message to the process (a replay's play, pause, seek, step, speed; a simulated match's referee
// commands and placements). What it refuses comes back as a reply (socket.onmessage).
view.send = (message) => {
  if (view.socket && view.socket.readyState === WebSocket.OPEN) {
    view.socket.send(JSON.stringify(message));
  }
};
window.playmakerView = view; // for tests and the console

const canvas = document.getElementById('field');
const ctx = canvas.getContext('2d');

function connect() {
  const socket = new WebSocket(`ws://${location.host}/ws`);
  view.socket = socket;
  socket.onopen = () => { setText('connection', 'live'); };
  socket.onmessage = (event) => {
    const s = JSON.parse(event.data);
    if (s.reply) { // the process's answer to a message the page sent
      view.lastReply = s;
      setText('notice', s.reply === 'error' ? `refused: ${s.error}` : '');
      return;
    }
    view.latest = s;
    view.received += 1;
    noteWeights(s);
    if (view.onSnapshot) view.onSnapshot(s); // a test's (or the console's) watcher
    // A paused live view keeps what it shows; the match goes on behind it.
    if (view.paused && !s.replay) {
      setText('connection', `paused at ${view.snapshot ? view.snapshot.t_s.toFixed(1) : '–'} s; live at ${s.t_s.toFixed(1)} s`);
      return;
    }
    show(s);
  };
  socket.onclose = () => {
    // The process went away or restarted: try again, quietly.
    setText('connection', 'disconnected; retrying');
    setTimeout(connect, 1000);
  };
}

// Makes `s` the snapshot drawn and shown.
function show(s) {
  // A seek (or a jump of the clock): the old trail would draw a line across the field.
  if (view.snapshot && (s.t_s < view.snapshot.t_s || s.t_s - view.snapshot.t_s > 0.5)) {
    view.trail = [];
  }
  view.snapshot = s;
  if (s.ball) {
    const last = view.trail[view.trail.length - 1];
    if (!last || last[0] !== s.ball[0] || last[1] !== s.ball[1]) view.trail.push(s.ball);
    if (view.trail.length > kTrailFrames) view.trail.shift();
  }
  showHeader(s);
}

// The weights' history of each team: a point whenever they change (and on a jump back of the
// clock, a replay's seek, it starts again).
function noteWeights(s) {
  for (const team of s.teams) {
    const h = view.weightHistory[team.color];
    if (!h || !team.weights || team.weights.length === 0) continue;
    const plays = team.weights.map((w) => w.play);
    const w = team.weights.map((x) => x.weight);
    const last = h[h.length - 1];
    if (last && s.t_s < last.t) h.length = 0;
    if (plays.join('\n') !== view.weightPlays[team.color].join('\n')) {
      view.weightPlays[team.color] = plays;
      h.length = 0;
    }
    const top = h[h.length - 1];
    if (!top || top.w.some((x, i) => x !== w[i])) {
      h.push({ t: s.t_s, w });
      if (h.length > kMaxWeightPoints) h.splice(0, h.length - kMaxWeightPoints);
    }
  }
}

// A team's weights over the game: one line per play, its weight against time, the play
// running drawn thicker.
function drawWeights(s) {
  for (const color of ['blue', 'yellow']) {
    const c = document.getElementById(`weights-${color}`);
    const h = view.weightHistory[color];
    const plays = view.weightPlays[color];
    const team = s.teams.find((t) => t.color === color);
    c.parentElement.hidden = h.length === 0;
    if (h.length === 0) continue;
    const dpr = window.devicePixelRatio || 1;
    const width = Math.floor(c.clientWidth * dpr);
    const height = Math.floor(c.clientHeight * dpr);
    if (c.width !== width || c.height !== height) { c.width = width; c.height = height; }
    const g = c.getContext('2d');
    g.clearRect(0, 0, width, height);
    const t0 = h[0].t;
    const t1 = Math.max(s.t_s, h[h.length - 1].t, t0 + 1);
    let wMax = 0;
    for (const p of h) for (const x of p.w) wMax = Math.max(wMax, x);
    if (!(wMax > 0)) wMax = 1;
    const pad = 3 * dpr;
    const X = (t) => pad + ((t - t0) / (t1 - t0)) * (width - 2 * pad);
    const Y = (w) => height - pad - (w / wMax) * (height - 2 * pad);
    plays.forEach((name, i) => {
      g.strokeStyle = kPalette[i % kPalette.length];
      g.lineWidth = (team && team.play === name ? 2.5 : 1) * dpr;
      g.beginPath();
      // A step line: a weight holds until it changes.
      g.moveTo(X(h[0].t), Y(h[0].w[i]));
      for (let k = 1; k < h.length; ++k) {
        g.lineTo(X(h[k].t), Y(h[k - 1].w[i]));
        g.lineTo(X(h[k].t), Y(h[k].w[i]));
      }
      g.lineTo(X(t1), Y(h[h.length - 1].w[i]));
      g.stroke();
    });
    const legend = plays.map((name, i) => `<span><i style="background:${kPalette[i % kPalette.length]}"></i>` +
      `${escapeHtml(name)} ${h[h.length - 1].w[i].toFixed(2)}</span>`).join('');
    const el = document.getElementById(`legend-${color}`);
    if (el.innerHTML !== legend) el.innerHTML = legend;
  }
}

function setText(id, text) {
  const el = document.getElementById(id);
  if (el.textContent !== text) el.textContent = text;
}

function showHeader(s) {
  setText('score-blue', String(s.score.blue));
  setText('score-yellow', String(s.score.yellow));
  setText('clock', `${s.t_s.toFixed(1)} s`);
  const left = s.referee.stage_time_left_s;
  setText('referee', `${s.referee.command} · ${s.referee.stage}` +
    (left > 0 ? ` · ${Math.ceil(left)} s left` : ''));
  document.getElementById('match-over').hidden = !s.match_over;
  for (const color of ['blue', 'yellow']) {
    const team = s.teams.find((t) => t.color === color);
    setText(`play-${color}`, team ? (team.play || '(none)') : '–');
    setText(`step-${color}`, team && team.play
      ? `step ${team.step}` + (team.play_elapsed_s !== undefined ? ` · ${team.play_elapsed_s.toFixed(1)} s` : '') : '');
    setText(`phase-${color}`, team ? team.phase + (team.vision_stale ? ' · vision stale' : '') : '');
    setText(`predicates-${color}`, team ? team.predicates.join(' ') : '');
  }
  const t = s.timing;
  setText('timing', `tick p50 ${t.tick_p50_ms.toFixed(2)} ms · p99 ${t.tick_p99_ms.toFixed(2)} ms` +
    (s.speed_x > 0 ? ` · ${s.speed_x}× real time` : ''));
  const ages = s.teams.filter((team) => team.vision_age_ms !== null && team.vision_age_ms !== undefined)
    .map((team) => `${team.color} ${team.vision_age_ms.toFixed(0)} ms`);
  setText('vision-age', ages.length ? `· vision age ${ages.join(', ')}` : '');
  if (!s.replay && !view.paused) setText('connection', 'live');
  document.getElementById('live-pause').hidden = !!s.replay;
  document.getElementById('referee-bar').hidden = !s.sim_control || s.match_over;
  showRobotTable(s);
  showRobotDetail(s);
  drawWeights(s);
  showReplay(s);
}

function fmt(v, digits = 0) {
  return v === null || v === undefined ? '–' : Number(v).toFixed(digits);
}

// The robot clicked (or else the one under the mouse): everything the snapshot knows of it.
function showRobotDetail(s) {
  const which = view.selected || view.hovered;
  const body = document.querySelector('#robot-detail tbody');
  const rows = [];
  let title = '(hover or click one)';
  if (which) {
    const r = s.robots.find((q) => q.team === which.team && q.id === which.id);
    const team = s.teams.find((t) => t.color === which.team);
    const p = team && team.robots.find((q) => q.id === which.id);
    title = `${which.team} ${which.id}` + (view.selected ? ' (click the field to let go)' : '');
    const row = (k, v) => rows.push(`<tr><td>${k}</td><td>${escapeHtml(String(v))}</td></tr>`);
    if (r) row('pose', `(${fmt(r.x)}, ${fmt(r.y)}) mm, ${fmt(r.theta * 180 / Math.PI)}°`);
    else row('pose', 'not on the field');
    if (p) {
      row('tactic', p.tactic + (p.params ? ` ${p.params}` : ''));
      row('role', p.role < 0 ? 'outside the play' : `${p.role} of ${team.play}`);
      if (p.job !== undefined && p.job !== '') {
        const why = [p.job];
        if (p.opportunist) why.push('opportunist: runs the play\'s opportunity tactic');
        if (p.held) why.push('held: may not move now (halt or a restart)');
        row('why', why.join('; '));
        row('status', `${p.status}; path ${p.plan}`);
      }
      row('target', p.target ? `(${fmt(p.target[0])}, ${fmt(p.target[1])}) mm` : 'none (velocity or stop)');
      if (p.vel) row('velocity', `(${fmt(p.vel[0])}, ${fmt(p.vel[1])}) mm/s, ${fmt(p.angular, 2)} rad/s`);
      const c = p.command;
      if (c) {
        row('command', c.halt ? 'halt' : `(${fmt(c.vel[0])}, ${fmt(c.vel[1])}) mm/s robot frame, ` +
          `${fmt(c.angular, 2)} rad/s`);
        row('kicker', (c.kick > 0 ? `${c.chip ? 'chip' : 'flat'} ${fmt(c.kick, 1)} m/s` : 'off') +
          `, dribbler ${fmt(c.dribbler, 2)}`);
      }
    } else if (r) {
      row('team', team ? 'not commanded this frame' : 'not ours: only what vision sees');
    }
  }
  setText('robot-title', title);
  const html = rows.join('');
  if (body.innerHTML !== html) body.innerHTML = html;
}

// The referee's buttons of a simulated match; a placement's button waits for a click on the
// field for its target.
function setUpReferee() {
  for (const b of document.querySelectorAll('#referee-bar button')) {
    b.addEventListener('click', () => {
      const command = b.dataset.command;
      setText('notice', '');
      if (b.dataset.target) {
        view.placing = view.placing === command ? null : command;
        for (const q of document.querySelectorAll('#referee-bar button')) {
          q.classList.toggle('armed', q.dataset.command === view.placing);
        }
        if (view.placing) setText('notice', 'click the field where the ball is to be placed');
        return;
      }
      view.send({ cmd: 'referee', command });
    });
  }
  const pause = document.getElementById('live-pause');
  pause.addEventListener('click', () => {
    view.paused = !view.paused;
    pause.textContent = view.paused ? 'resume (live)' : 'pause view';
    pause.classList.toggle('paused', view.paused);
    // Back to live: straight to the newest snapshot.
    if (!view.paused && view.latest) show(view.latest);
  });
}

function showReplay(s) {
  const bar = document.getElementById('replay');
  bar.hidden = !s.replay;
  if (!s.replay) return;
  const r = s.replay;
  const seek = document.getElementById('replay-seek');
  if (seek.max !== String(r.duration_s)) seek.max = String(r.duration_s);
  if (!view.seeking) seek.value = String(s.t_s);
  setText('replay-time', `${s.t_s.toFixed(2)} s`);
  setText('replay-toggle', r.playing ? 'pause' : 'play');
  const speed = document.getElementById('replay-speed');
  if (document.activeElement !== speed && Number(speed.value) !== r.speed_x) {
    speed.value = String(r.speed_x);
  }
  if (view.timeline === null) {
    view.timeline = { marks: [] };
    fetch('timeline.json').then((res) => res.json()).then((t) => {
      view.timeline = t;
      drawTimeline();
    });
  }
}

// The goals (tall marks) and play changes (short ones) under the seek bar, in team colours.
function drawTimeline() {
  const c = document.getElementById('timeline');
  const t = view.timeline;
  const dpr = window.devicePixelRatio || 1;
  c.width = Math.floor(c.clientWidth * dpr);
  c.height = Math.floor(c.clientHeight * dpr);
  const g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  if (!t || !(t.duration_s > 0)) return;
  for (const m of t.marks) {
    const x = Math.round((m.t_s / t.duration_s) * (c.width - 1));
    g.fillStyle = kColors[m.team] || '#888';
    if (m.goal) {
      g.fillRect(x - dpr, 0, 3 * dpr, c.height);
    } else {
      g.globalAlpha = 0.7;
      g.fillRect(x, m.team === 'blue' ? 0 : c.height / 2, dpr, c.height / 2);
      g.globalAlpha = 1;
    }
  }
}

function setUpReplayControls() {
  const seek = document.getElementById('replay-seek');
  seek.addEventListener('input', () => {
    view.seeking = true;
    view.send({ cmd: 'seek', t_s: Number(seek.value) });
  });
  seek.addEventListener('change', () => { view.seeking = false; });
  document.getElementById('replay-toggle').addEventListener('click', () => view.send({ cmd: 'toggle' }));
  document.getElementById('replay-back').addEventListener('click', () => view.send({ cmd: 'step', frames: -1 }));
  document.getElementById('replay-forward').addEventListener('click', () => view.send({ cmd: 'step', frames: 1 }));
  document.getElementById('replay-speed').addEventListener('change', (e) => {
    view.send({ cmd: 'speed', x: Number(e.target.value) });
  });
  document.addEventListener('keydown', (e) => {
    if (!view.snapshot || !view.snapshot.replay || e.target.tagName === 'SELECT') return;
    if (e.key === ' ') { view.send({ cmd: 'toggle' }); e.preventDefault(); }
    if (e.key === 'ArrowLeft') view.send({ cmd: 'step', frames: -1 });
    if (e.key === 'ArrowRight') view.send({ cmd: 'step', frames: 1 });
  });
  window.addEventListener('resize', drawTimeline);
}

function showRobotTable(s) {
  const rows = [];
  for (const team of s.teams) {
    for (const r of team.robots) {
      rows.push(`<tr class="${team.color}"><td>${team.color}</td><td>${r.id}</td>` +
        `<td>${r.role < 0 ? 'goalie' : r.role}</td><td>${escapeHtml(r.tactic)}</td></tr>`);
    }
  }
  const body = document.querySelector('#robots tbody');
  const html = rows.join('');
  if (body.innerHTML !== html) body.innerHTML = html;
}

function escapeHtml(text) {
  return text.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

// The transform from the vision frame (mm, +y up) to canvas pixels, fitting the walled field.
function fieldTransform(f, width, height) {
  const halfX = f.length / 2 + f.boundary + f.goal_depth + kMarginMm;
  const halfY = f.width / 2 + f.boundary + kMarginMm;
  const scale = Math.min(width / (2 * halfX), height / (2 * halfY));
  return { scale, cx: width / 2, cy: height / 2 };
}

function draw() {
  requestAnimationFrame(draw);
  const s = view.snapshot;
  const dpr = window.devicePixelRatio || 1;
  const width = Math.floor(canvas.clientWidth * dpr);
  const height = Math.floor(canvas.clientHeight * dpr);
  const resized = canvas.width !== width || canvas.height !== height;
  if (resized) { canvas.width = width; canvas.height = height; }
  if (!s || (!resized && s.frame === view.drawnFrame)) return;
  view.drawnFrame = s.frame;
  const f = s.field;
  const tf = fieldTransform(f, width, height);
  view.tf = tf;
  // Millimetres of the vision frame to pixels: +x right, +y up.
  ctx.setTransform(tf.scale, 0, 0, -tf.scale, tf.cx, tf.cy);
  ctx.fillStyle = '#1d6b34';
  ctx.fillRect(-width / tf.scale, -height / tf.scale, 2 * width / tf.scale, 2 * height / tf.scale);
  drawField(f, tf.scale);
  drawBall(s, tf.scale);
  for (const team of s.teams) drawPlans(s, team, tf.scale);
  for (const r of s.robots) drawRobot(r, f.robot_radius, tf.scale);
  const sel = view.selected || view.hovered;
  const r = sel && s.robots.find((q) => q.team === sel.team && q.id === sel.id);
  if (r) {
    ctx.beginPath();
    ctx.arc(r.x, r.y, f.robot_radius + 35, 0, 2 * Math.PI);
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = Math.max(8, 1.5 / tf.scale);
    ctx.stroke();
  }
  drawLabels(s, tf);
}

function drawField(f, scale) {
  const hl = f.length / 2;
  const hw = f.width / 2;
  ctx.lineWidth = Math.max(10, 1.5 / scale);
  ctx.strokeStyle = '#e8e8e8';
  ctx.strokeRect(-hl, -hw, f.length, f.width);
  line(0, -hw, 0, hw);
  line(-hl, 0, hl, 0);
  ctx.beginPath();
  ctx.arc(0, 0, f.center_circle_radius, 0, 2 * Math.PI);
  ctx.stroke();
  for (const side of [-1, 1]) {
    // Defense area, goal and penalty mark of the goal at side * x.
    const x0 = side * hl;
    ctx.strokeRect(Math.min(x0, x0 - side * f.defense_depth), -f.defense_width / 2,
      f.defense_depth, f.defense_width);
    ctx.strokeStyle = '#bbbbbb';
    ctx.strokeRect(Math.min(x0, x0 + side * f.goal_depth), -f.goal_width / 2, f.goal_depth,
      f.goal_width);
    ctx.strokeStyle = '#e8e8e8';
    ctx.beginPath();
    ctx.arc(side * (hl - f.penalty_mark_distance), 0, Math.max(10, 2 / scale), 0, 2 * Math.PI);
    ctx.fillStyle = '#e8e8e8';
    ctx.fill();
  }
}

function line(x0, y0, x1, y1) {
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
}

function drawBall(s, scale) {
  const t = view.trail;
  for (let i = 1; i < t.length; ++i) {
    ctx.strokeStyle = `rgba(255, 140, 0, ${(i / t.length) * 0.8})`;
    ctx.lineWidth = Math.max(8, 2 / scale);
    line(t[i - 1][0], t[i - 1][1], t[i][0], t[i][1]);
  }
  if (!s.ball) return;
  const r = Math.max(s.field.ball_radius, 3 / scale);
  const h = s.ball_height || 0;
  if (h > 0) {
    // A chip in the air: its shadow on the floor, the ball drawn larger the higher it is.
    ctx.beginPath();
    ctx.arc(s.ball[0], s.ball[1], r, 0, 2 * Math.PI);
    ctx.fillStyle = 'rgba(0, 0, 0, 0.35)';
    ctx.fill();
  }
  ctx.beginPath();
  ctx.arc(s.ball[0], s.ball[1], r * (1 + h / 250), 0, 2 * Math.PI);
  ctx.fillStyle = '#ff8c00';
  ctx.fill();
  if (h > 0) {
    ctx.strokeStyle = '#ffffff';
    ctx.lineWidth = Math.max(4, 1 / scale);
    ctx.stroke();
  }
}

// A team's planned paths and targets, under its robots.
function drawPlans(s, team, scale) {
  const color = kColors[team.color];
  for (const plan of team.robots) {
    const robot = s.robots.find((r) => r.team === team.color && r.id === plan.id);
    if (plan.path.length > 0 && robot) {
      ctx.strokeStyle = color;
      ctx.globalAlpha = 0.6;
      ctx.lineWidth = Math.max(8, 1.5 / scale);
      ctx.beginPath();
      ctx.moveTo(robot.x, robot.y);
      for (const p of plan.path) ctx.lineTo(p[0], p[1]);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
    if (plan.target) {
      const d = Math.max(30, 5 / scale);
      ctx.strokeStyle = color;
      ctx.lineWidth = Math.max(8, 1.5 / scale);
      line(plan.target[0] - d, plan.target[1] - d, plan.target[0] + d, plan.target[1] + d);
      line(plan.target[0] - d, plan.target[1] + d, plan.target[0] + d, plan.target[1] - d);
    }
  }
}

function drawRobot(r, radius, scale) {
  ctx.beginPath();
  // The flat front of an SSL robot: the arc leaves out about 90 degrees around the heading.
  const gap = 0.7;
  ctx.arc(r.x, r.y, radius, r.theta + gap, r.theta - gap + 2 * Math.PI);
  ctx.closePath();
  ctx.fillStyle = kColors[r.team] || '#888';
  ctx.fill();
  ctx.lineWidth = Math.max(6, 1 / scale);
  ctx.strokeStyle = '#111';
  ctx.stroke();
  ctx.strokeStyle = '#111';
  line(r.x, r.y, r.x + radius * Math.cos(r.theta), r.y + radius * Math.sin(r.theta));
}

// Text is drawn in pixels (not flipped): ids on the robots, role and tactic below ours.
function drawLabels(s, tf) {
  const px = (x, y) => [tf.cx + x * tf.scale, tf.cy - y * tf.scale];
  const dpr = window.devicePixelRatio || 1;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  const plans = new Map();
  for (const team of s.teams) for (const p of team.robots) plans.set(`${team.color}/${p.id}`, p);
  for (const r of s.robots) {
    const [x, y] = px(r.x, r.y);
    ctx.font = `bold ${Math.round(11 * dpr)}px system-ui, sans-serif`;
    ctx.fillStyle = '#111';
    ctx.fillText(String(r.id), x, y);
    const plan = plans.get(`${r.team}/${r.id}`);
    if (plan) {
      ctx.font = `${Math.round(10 * dpr)}px system-ui, sans-serif`;
      ctx.fillStyle = '#f0f0f0';
      const role = plan.role < 0 ? 'goalie' : `role ${plan.role}`;
      ctx.fillText(`${plan.tactic} · ${role}`, x, y + (s.field.robot_radius * tf.scale) + 9 * dpr);
    }
  }
}

// A live match: the ball or a robot dragged with the mouse is placed there in the simulator.
function setUpDragging() {
  const toField = (e) => {
    const r = canvas.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    const tf = view.tf;
    return [((e.clientX - r.left) * dpr - tf.cx) / tf.scale, -((e.clientY - r.top) * dpr - tf.cy) / tf.scale];
  };
  const placeMessage = (d, p) => (d.kind === 'ball'
    ? { cmd: 'place_ball', x: Math.round(p[0]), y: Math.round(p[1]) }
    : { cmd: 'place_robot', team: d.team, id: d.id, x: Math.round(p[0]), y: Math.round(p[1]) });
  const robotAt = (s, p) => s.robots.find((q) => Math.hypot(q.x - p[0], q.y - p[1]) < s.field.robot_radius + 30);
  canvas.addEventListener('mousedown', (e) => {
    const s = view.snapshot;
    if (!s || !view.tf) return;
    const p = toField(e);
    if (view.placing) {
      view.send({ cmd: 'referee', command: view.placing, x: Math.round(p[0]), y: Math.round(p[1]) });
      view.placing = null;
      for (const q of document.querySelectorAll('#referee-bar button')) q.classList.remove('armed');
      setText('notice', '');
      return;
    }
    const hit = robotAt(s, p);
    view.selected = hit ? { team: hit.team, id: hit.id } : null;
    showRobotDetail(s);
    view.dragMoved = false;
    view.drawnFrame = -1; // the selection's ring
    if (!s.sim_control || s.match_over || view.paused) return;
    const near = Math.max(120, 12 / view.tf.scale);
    if (s.ball && Math.hypot(s.ball[0] - p[0], s.ball[1] - p[1]) < near) {
      view.dragging = { kind: 'ball' };
    } else {
      if (hit) view.dragging = { kind: 'robot', team: hit.team, id: hit.id };
    }
    if (view.dragging) e.preventDefault();
  });
  canvas.addEventListener('mousemove', (e) => {
    const s = view.snapshot;
    if (!view.dragging) {
      if (!s || !view.tf) return;
      const hit = robotAt(s, toField(e));
      const was = view.hovered;
      view.hovered = hit ? { team: hit.team, id: hit.id } : null;
      if (!was !== !view.hovered || (was && (was.team !== hit.team || was.id !== hit.id))) {
        showRobotDetail(s);
        view.drawnFrame = -1; // the hover's ring
      }
      return;
    }
    view.dragMoved = true;
    const now = performance.now();
    if (now - view.lastDragSent < 30) return; // about a display frame
    view.lastDragSent = now;
    view.send(placeMessage(view.dragging, toField(e)));
  });
  window.addEventListener('mouseup', (e) => {
    if (!view.dragging) return;
    // A click without moving selects the robot; it is not placed where it stands.
    if (view.dragMoved) view.send(placeMessage(view.dragging, toField(e)));
    view.dragging = null;
  });
}

setUpReplayControls();
setUpReferee();
setUpDragging();
connect();
requestAnimationFrame(draw);
