/* cell3d_fixture.js: the renderer alone, on fixture parts (tests/web/test_web.py).
** The test inlines three.js, OrbitControls, cell3d.js and this file into one
** page and sets window.FIXTURE_LINKS (the arm's links, from micc) before it.
** window.fixture lets the test pick a view and read project(). */
(function () {
  'use strict';
  var parts = [
    { name: 'part1', location: [5, 5, 0], size: [1, 1, 1], orientation: { pitch: -90, roll: 0, grip: 1 },
      colour: 'red', attributes: { colour: 'red', shape: 'cube', size: 'small' }, on: 'table' },
    { name: 'part2', location: [5, -5, 0], size: [1.5, 1.5, 1.5], orientation: { pitch: -90, roll: 0, grip: 1.5 },
      colour: 'green', on: 'table' },
    { name: 'part3', location: [8, 0, 0], size: [4, 2, 1], orientation: { pitch: -90, roll: 0, grip: 2 },
      colour: 'blue', on: 'table' },
    { name: 'part4', location: [12, 4, 0], size: [1, 1, 1], colour: null,
      attributes: { colour: 'yellow' }, on: 'table' },
    { name: 'part5', location: [13.5, -4, 0], size: [1, 1, 1], colour: 'white', on: 'table' },
    { name: 'part6', location: [14, 1, 0], size: [1, 1, 1], colour: 'black', on: 'table' },
    { name: 'part7', location: [10, 8, 0], size: [1, 1, 1], colour: 'dark red', on: 'table' },
    { name: 'part8', location: [15, -8, 0], size: [4, 1, 1], orientation: { pitch: -90, roll: 90, grip: 1 },
      colour: 'blue', on: 'table' },
    { name: 'part9', location: [3, 9, 0], size: [1.5, 1.5, 1], colour: 'yellow', on: 'gripper' }
  ];
  var el = document.getElementById('cell');
  var cell = RVGCell.create(el, { view: 'top' });
  cell.setParts(parts);
  cell.setArm(window.FIXTURE_LINKS, 'part9');
  window.fixture = {
    parts: parts,
    links: window.FIXTURE_LINKS,
    cell: cell,
    view: function (v) { cell.view(v); return v; },
    project: function (p) { return cell.project(p); },
    colour: function (c) { return RVGCell.colourOf(c); },
    unknown: function () {
      cell.setArm(null);
      var d = Array.prototype.filter.call(el.querySelectorAll('div'), function (x) {
        return x.textContent === 'arm position unknown';
      })[0];
      var shown = !!d && getComputedStyle(d).display !== 'none';
      cell.setArm(window.FIXTURE_LINKS, 'part9');
      return shown;
    },
    bad: function () {
      var msgs = [];
      [function () { cell.setParts([{ name: 'x', location: [1, 2], size: [1, 1, 1] }]); },
       function () { cell.setParts([{ name: 'x', location: [1, 2, 0], size: [1, -1, 1] }]); },
       function () { cell.setArm({ base: [0, 0, 0] }); },
       function () { cell.view('sideways'); }].forEach(function (f) {
        try { f(); msgs.push('no error'); } catch (e) { msgs.push(String(e.message)); }
      });
      cell.setParts(parts);
      return msgs;
    }
  };
  document.body.setAttribute('data-ready', 'yes');
})();
