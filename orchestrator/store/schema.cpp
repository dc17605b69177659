#include "orchestrator/store/schema.h"

namespace twinmix::orchestrator {
namespace {

constexpr const char* kInitialSchema = R"sql(
CREATE TABLE studies (
  study_id        TEXT PRIMARY KEY,
  name            TEXT NOT NULL,
  description     TEXT NOT NULL,
  tier            TEXT NOT NULL,
  model_version   TEXT NOT NULL,
  spec_json       TEXT NOT NULL,
  parameters_json TEXT NOT NULL,
  submitted_at    TEXT NOT NULL,
  cancelled_at    TEXT
);
CREATE INDEX studies_by_name ON studies(name, submitted_at);

CREATE TABLE runs (
  run_id            TEXT PRIMARY KEY,
  model_version     TEXT NOT NULL,
  scene_json        TEXT NOT NULL,
  status            TEXT NOT NULL CHECK (status IN
                      ('queued', 'running', 'completed', 'failed', 'unstable', 'cancelled')),
  attempt           INTEGER NOT NULL DEFAULT 0,
  failures          INTEGER NOT NULL DEFAULT 0,
  max_attempts      INTEGER NOT NULL,
  queue_seq         INTEGER NOT NULL,
  progress          REAL NOT NULL DEFAULT 0,
  sim_time_s        REAL,
  end_time_s        REAL,
  step              INTEGER,
  eta_s             REAL,
  elapsed_s         REAL,
  backend           TEXT,
  job               TEXT,
  particles_fluid   INTEGER,
  particles_wall    INTEGER,
  steps             INTEGER,
  time_s            REAL,
  wall_seconds      REAL,
  exit_code         INTEGER,
  exit_signal       INTEGER,
  error             TEXT,
  warnings_json     TEXT,
  diagnostics_json  TEXT,
  created_at        TEXT NOT NULL,
  started_at        TEXT,
  finished_at       TEXT,
  updated_at        TEXT NOT NULL
);
CREATE INDEX runs_by_queue ON runs(status, queue_seq);

CREATE TABLE study_runs (
  study_id        TEXT NOT NULL REFERENCES studies(study_id),
  point           INTEGER NOT NULL,
  run_id          TEXT NOT NULL REFERENCES runs(run_id),
  parameters_json TEXT NOT NULL,
  PRIMARY KEY (study_id, point)
);
CREATE INDEX study_runs_by_run ON study_runs(run_id);

CREATE TABLE provenance (
  run_id          TEXT NOT NULL REFERENCES runs(run_id),
  attempt         INTEGER NOT NULL,
  git_commit      TEXT,
  git_dirty       INTEGER,
  build_type      TEXT,
  build_flags     TEXT,
  compiler        TEXT,
  eigen_version   TEXT,
  hdf5_version    TEXT,
  sqlite_version  TEXT,
  httplib_version TEXT,
  json_version    TEXT,
  host            TEXT,
  cpu_model       TEXT,
  threads         INTEGER,
  started_at      TEXT,
  finished_at     TEXT,
  wall_seconds    REAL,
  command         TEXT,
  backend         TEXT,
  job             TEXT,
  detail_json     TEXT NOT NULL,
  PRIMARY KEY (run_id, attempt)
);

CREATE TABLE curves (
  run_id TEXT NOT NULL REFERENCES runs(run_id),
  volume TEXT NOT NULL CHECK (volume IN ('one', 'two')),
  idx    INTEGER NOT NULL,
  t_s    REAL NOT NULL,
  m      REAL,
  PRIMARY KEY (run_id, volume, idx)
) WITHOUT ROWID;

CREATE TABLE metrics (
  run_id TEXT NOT NULL REFERENCES runs(run_id),
  name   TEXT NOT NULL,
  value  REAL,
  PRIMARY KEY (run_id, name)
) WITHOUT ROWID;

CREATE TABLE events (
  event_id    INTEGER PRIMARY KEY AUTOINCREMENT,
  at          TEXT NOT NULL,
  study_id    TEXT,
  run_id      TEXT,
  attempt     INTEGER,
  kind        TEXT NOT NULL,
  message     TEXT NOT NULL,
  detail_json TEXT
);
CREATE INDEX events_by_run ON events(run_id, event_id);
CREATE INDEX events_by_study ON events(study_id, event_id);

-- The last point of each curve.
CREATE VIEW run_final_mixing AS
SELECT c.run_id, c.volume, c.t_s AS final_t_s, c.m AS final_m
FROM curves c
JOIN (SELECT run_id, volume, MAX(idx) AS idx FROM curves GROUP BY run_id, volume) last
  USING (run_id, volume, idx);

-- The first time <M> reaches 0.8 and 0.9, interpolated linearly between the two samples that
-- bracket the crossing; NULL when it never does.
CREATE VIEW run_mixing_times AS
WITH ordered AS (
  SELECT run_id, volume, idx, t_s, m,
         LAG(t_s) OVER w AS t_prev, LAG(m) OVER w AS m_prev
  FROM curves WINDOW w AS (PARTITION BY run_id, volume ORDER BY idx)
),
levels(level) AS (VALUES (0.8), (0.9)),
first_reach AS (
  SELECT o.run_id, o.volume, l.level, MIN(o.idx) AS idx
  FROM ordered o JOIN levels l ON o.m >= l.level
  GROUP BY o.run_id, o.volume, l.level
),
reach AS (
  SELECT f.run_id, f.volume, f.level,
         CASE WHEN o.m_prev IS NULL OR o.m = o.m_prev THEN o.t_s
              ELSE o.t_prev + (f.level - o.m_prev) * (o.t_s - o.t_prev) / (o.m - o.m_prev)
         END AS t_s
  FROM first_reach f JOIN ordered o USING (run_id, volume, idx)
)
SELECT v.run_id, v.volume,
       MAX(CASE WHEN r.level = 0.8 THEN r.t_s END) AS t_m08_s,
       MAX(CASE WHEN r.level = 0.9 THEN r.t_s END) AS t_m09_s
FROM (SELECT DISTINCT run_id, volume FROM curves) v
LEFT JOIN reach r USING (run_id, volume)
GROUP BY v.run_id, v.volume;

-- One row per run: state, size, cost and the mixing figures of both volumes.
CREATE VIEW run_summary AS
SELECT r.run_id, r.status, r.attempt, r.progress, r.sim_time_s, r.end_time_s, r.eta_s,
       r.particles_fluid, r.particles_wall, r.steps, r.time_s, r.wall_seconds,
       f1.final_m AS final_m_one, f2.final_m AS final_m_two,
       t1.t_m08_s AS t_m08_one_s, t1.t_m09_s AS t_m09_one_s,
       t2.t_m08_s AS t_m08_two_s, t2.t_m09_s AS t_m09_two_s,
       r.exit_code, r.exit_signal, r.error
FROM runs r
LEFT JOIN run_final_mixing f1 ON f1.run_id = r.run_id AND f1.volume = 'one'
LEFT JOIN run_final_mixing f2 ON f2.run_id = r.run_id AND f2.volume = 'two'
LEFT JOIN run_mixing_times t1 ON t1.run_id = r.run_id AND t1.volume = 'one'
LEFT JOIN run_mixing_times t2 ON t2.run_id = r.run_id AND t2.volume = 'two';

-- A study's parameters, one row per (point, parameter); the per-study views study_<id> have
-- them as columns.
CREATE VIEW study_run_parameters AS
SELECT sr.study_id, sr.point, sr.run_id, p.key AS parameter, p.value AS value
FROM study_runs sr, json_each(sr.parameters_json) p;

-- Runs of each study by state, and overall progress (finished runs count as 1).
CREATE VIEW study_status AS
SELECT s.study_id, s.name, s.tier, s.submitted_at, s.cancelled_at,
       COUNT(*) AS runs,
       SUM(r.status = 'queued') AS queued,
       SUM(r.status = 'running') AS running,
       SUM(r.status = 'completed') AS completed,
       SUM(r.status = 'failed') AS failed,
       SUM(r.status = 'unstable') AS unstable,
       SUM(r.status = 'cancelled') AS cancelled,
       AVG(CASE WHEN r.status IN ('queued', 'running') THEN r.progress ELSE 1.0 END) AS progress
FROM studies s
JOIN study_runs sr ON sr.study_id = s.study_id
JOIN runs r ON r.run_id = sr.run_id
GROUP BY s.study_id;
)sql";

}  // namespace

const std::vector<Migration>& migrations() {
  static const std::vector<Migration> list = {
      {1, "studies, runs, provenance, curves, metrics, events and their views", kInitialSchema},
  };
  return list;
}

int latest_schema_version() { return migrations().back().version; }

}  // namespace twinmix::orchestrator
