// Box2D's profiling timer, switched off for every process that links the
// simulator.
//
// Why: b2World::Step times each of its phases for b2World::GetProfile() with
// b2Timer, i.e. gettimeofday, about ten times a step. Nothing here reads that
// profile, and those clock reads were 17-20 % of the CPU time of a teaching
// session or an evaluation after the laser's ray casts were culled (perf, see
// docs/performance.md). Box2D 2.4.1 has no switch for it. Box2D calls these
// three functions through its PLT, so the definitions below (in a library the
// executable loads before libbox2d) take their place; the physics is Box2D's,
// unchanged, and the simulation gives the same bits (the sweeps' CSVs are
// identical). Only the numbers of b2World::GetProfile() read 0.
#include <box2d/b2_timer.h>

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0f; }
