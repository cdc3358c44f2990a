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
  lastDragSent: 0,
};
// A message to the process (a replay's play, pause, seek, step, speed).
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
    // A seek (or a jump of the clock): the old trail would draw a line across the field.
    if (view.snapshot && (s.t_s < view.snapshot.t_s || s.t_s - view.snapshot.t_s > 0.5)) {
      view.trail = [];
    }
    view.snapshot = s;
    view.received += 1;
    if (s.ball) {
      const last = view.trail[view.trail.length - 1];
      if (!last || last[0] !== s.ball[0] || last[1] !== s.ball[1]) view.trail.push(s.ball);
      if (view.trail.length > kTrailFrames) view.trail.shift();
    }
    showHeader(s);
  };
  socket.onclose = () => {
    // The process went away or restarted: try again, quietly.
    setText('connection', 'disconnected; retrying');
    setTimeout(connect, 1000);
  };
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
    setText(`step-${color}`, team && team.play ? `step ${team.step}` : '');
    setText(`phase-${color}`, team ? team.phase + (team.vision_stale ? ' · vision stale' : '') : '');
    setText(`predicates-${color}`, team ? team.predicates.join(' ') : '');
  }
  const t = s.timing;
  setText('timing', `tick p50 ${t.tick_p50_ms.toFixed(2)} ms · p99 ${t.tick_p99_ms.toFixed(2)} ms` +
    (s.speed_x > 0 ? ` · ${s.speed_x}× real time` : ''));
  showRobotTable(s);
  showReplay(s);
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
  ctx.beginPath();
  ctx.arc(s.ball[0], s.ball[1], Math.max(s.field.ball_radius, 3 / scale), 0, 2 * Math.PI);
  ctx.fillStyle = '#ff8c00';
  ctx.fill();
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
  canvas.addEventListener('mousedown', (e) => {
    const s = view.snapshot;
    if (!s || s.replay || s.match_over || !view.tf) return;
    const p = toField(e);
    const near = Math.max(120, 12 / view.tf.scale);
    if (s.ball && Math.hypot(s.ball[0] - p[0], s.ball[1] - p[1]) < near) {
      view.dragging = { kind: 'ball' };
    } else {
      const r = s.robots.find((q) => Math.hypot(q.x - p[0], q.y - p[1]) < s.field.robot_radius + 30);
      if (r) view.dragging = { kind: 'robot', team: r.team, id: r.id };
    }
    if (view.dragging) e.preventDefault();
  });
  canvas.addEventListener('mousemove', (e) => {
    if (!view.dragging) return;
    const now = performance.now();
    if (now - view.lastDragSent < 30) return; // about a display frame
    view.lastDragSent = now;
    view.send(placeMessage(view.dragging, toField(e)));
  });
  window.addEventListener('mouseup', (e) => {
    if (!view.dragging) return;
    view.send(placeMessage(view.dragging, toField(e)));
    view.dragging = null;
  });
}

setUpReplayControls();
setUpDragging();
connect();
requestAnimationFrame(draw);
