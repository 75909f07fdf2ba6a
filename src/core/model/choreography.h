// SPDX-License-Identifier: MIT
// choreography.h: the plain data of a choreography and of a computed result.
//
// A choreography gives n dancers' start and end positions on the stage (stage units, y down as on a
// screen, though nothing here depends on the orientation), a title, optional names, colours,
// whether a dancer keeps to straight lines, hand-holding links, pins (a dancer at a place at a
// time), key formations (every dancer at a place at a time) and the solver settings. Times run from
// 0 (start) to 1 (end). A straight dancer moves at constant speed along straight lines between its
// held places (start, key formations, pins, end) whatever the motion of the others.
//
// The stage says what the numbers mean on a real floor: file coordinates are stage units; the
// stage's corner of least x and y (its back-left corner as drawn, audience at the bottom) is at
// `corner`, and one metre or foot (`unit`) is `scale` file units, so a point (x, y) of the file lies
// (x - corner.x) / scale units from the stage's left edge and (y - corner.y) / scale from its top
// edge. `audience` names the edge the audience faces as drawn (y down), or none (drones, in the
// round). `hashes` says where a football field's hash marks are (drawn only on a field). Timing places the dance in counts and seconds: time t in [0, 1] is count 1 + t * counts,
// a count lasts 60 / tempo seconds, and count 1 falls `offset` seconds into the audio file named
// `audio` (kept by name only). Limits are what the spacing, speed and acceleration checks warn against
// (checks.h).
//
// A result holds f + 2 frames of n points: frame 0 is `start` and frame f + 1 is `end`, exactly; frame
// k is at time times[k], k / (f + 1) unless a pin or key formation between frames moved a frame to
// its time or added one there (timeline.h). `history[p]` is the steadiness error (steadiness.h) after
// pass p + 1, `error` that of the frames returned, `passes` the number of passes run.
//
// The bounds in the fields' comments are the constants of validation.h, which checks them.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <string>
#include <vector>

namespace samba {

using Point = Eigen::Vector2d;
using Formation = std::vector<Point>;

enum class Motion { Linear, Dynamic, Spiral, Sam, Lisama, Samba };
enum class Schedule { Halving, Fixed };
// Which choreography SAMBA returns: the solution of the anchored steadiness problem (anchored.h), or
// the passes of the paper's Algorithm 1 (algorithm1.h), which spread, schedule and step steer.
enum class Solver { Steady, Paper };

struct Settings {
  Motion motion = Motion::Samba;
  int frames = 30;            // f, the number of intermediate frames, 1..kMaxIntermediateFrames
  double radius = 150;        // r of the kernel (eq. 3), in [kMinRadius, kMaxRadius]
  Solver solver = Solver::Steady;
  bool apart = false;         // steady: keep every pair as far apart as straight lines would, up to
                              // the spacing limit (separation.h)
  int spread = 8;             // the paper's solver: starting spread d of Algorithm 1, 1..kMaxSpread
  Schedule schedule = Schedule::Halving;  // the paper's solver: how the spread goes down
  double step = 0.5;          // the paper's solver: fraction of the way towards the prediction, (0, 1]
  int maxPasses = 1000;       // pass cap, 0..kMaxPassCap (the first pass counts)
  double tolerance = 1e-6;    // steady: no sample moves by more than tolerance * size in a pass;
                              // paper: a steadiness error <= tolerance * size^2 (samba.h)
};

enum class Unit { Metre, Foot };
enum class Audience { Bottom, Top, Left, Right, None };
// A football field's hash marks: 60 ft from each sideline (college), 53 ft 4 in (high school) or
// 70 ft 9 in (the professional league).
enum class Hashes { College, HighSchool, Pro };

struct Stage {
  double width = 16;           // along x, in `unit`, kMinStageSize..kMaxStageSize
  double depth = 10;           // along y, in `unit`, kMinStageSize..kMaxStageSize
  Unit unit = Unit::Metre;
  Audience audience = Audience::Bottom;
  double scale = 50;           // file units per metre or foot, kMinStageScale..kMaxStageScale
  Point corner = Point::Zero();  // file coordinates of the stage's corner of least x and y
  Hashes hashes = Hashes::College;
};

struct Timing {
  double tempo = 120;  // beats (counts) per minute, kMinTempo..kMaxTempo
  int counts = 8;      // counts from the start (count 1) to the end (count 1 + counts), 1..kMaxCounts
  double offset = 0;   // seconds into the audio at count 1, |offset| <= kMaxOffsetSeconds
  std::string audio;   // the audio file's name, "" for none, at most kMaxAudioNameBytes bytes
};

struct Limits {
  double spacing = 0.75;  // metres: closer than this is a warning, (0, kMaxSpacingMetres]
  double speed = 3;       // metres per second: faster than this is a warning, (0, kMaxSpeedMetresPerSecond]
  double acceleration = 4;  // metres per second squared: more than this is a warning,
                            // (0, kMaxAccelerationMetresPerSecondSquared]
};

struct Dancer {
  std::string name;   // at most kMaxNameCharacters characters of one line ("" for none)
  std::string color;  // "" (the page picks one) or a CSS hex colour
  bool straight = false;  // straight lines at constant speed between its held places
};

struct Pin {
  int dancer = 0;
  double t = 0.5;  // in (0, 1)
  Point at = Point::Zero();
};

struct KeyFormation {
  double t = 0.5;  // in (0, 1), strictly increasing along the list
  Formation at;    // n points
};

struct Choreography {
  std::string title;  // the piece's name, at most kMaxTitleCharacters characters of one line ("" for none)
  Formation start;
  Formation end;
  std::vector<Dancer> dancers;               // empty or n entries
  std::vector<std::array<int, 2>> links;     // pairs of dancer indices
  std::vector<Pin> pins;
  std::vector<KeyFormation> formations;
  Settings settings;
  Stage stage;    // a file without one gets the stage that fits it (stage.h)
  Timing timing;
  Limits limits;
};

// Told after each pass of SAMBA (the first pass's number is 1) the steadiness error it left, so that
// a caller can show the progress of a long solve; empty: nobody listens.
using PassObserver = std::function<void(int pass, double error)>;

struct Result {
  std::vector<Formation> frames;  // f + 2 formations of n points (more with pins, see timeline.h)
  std::vector<double> times;      // the time of each frame: k / (f + 1) unless pins move it
  int passes = 0;
  double error = 0;
  std::vector<double> history;    // steadiness error after each pass
  int threads = 1;                 // how many threads shared the passes (the bits are the same)
};

}  // namespace samba
