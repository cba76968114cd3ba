/*
** test_steer.c -- SteerSuite test cases load (all of them, including those
** with an XML declaration after a comment), bad XML names its line, the
** standard scenarios run with metrics on both backends.
*/
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "steer/adapt_steer.h"
#include "test_util.h"

#define SUITE ADAPT_THIRDPARTY_DIR "/steersuite-testcases"

static void every_steersuite_case_loads(void **state) {
  (void)state;
  const char *dirs[2] = {SUITE, SUITE "/more"};
  int files = 0, skipped = 0;
  for (int d = 0; d < 2; d++) {
    DIR *dir = opendir(dirs[d]);
    if (!dir) { if (d == 0) { skip(); return; } continue; }
    struct dirent *e;
    while ((e = readdir(dir))) {
      size_t n = strlen(e->d_name);
      if (n < 5 || strcmp(e->d_name + n - 4, ".xml")) continue;
      char path[1024];
      snprintf(path, sizeof path, "%s/%s", dirs[d], e->d_name);
      adapt_steer_scenario s;
      adapt_error err;
      if (!adapt_steer_load_steersuite(path, 1, &s, &err)) {
        /* goals that chase or flee are refused */
        if (strstr(err.message, "only <seekStaticTarget>")) { skipped++; print_message("left out: %s\n", err.message); continue; }
        fail_msg("%s", err.message);
      }
      assert_true(s.agent_count > 0);
      adapt_steer_free(&s);
      files++;
    }
    closedir(dir);
  }
  print_message("%d SteerSuite test cases loaded, %d left out (goals other than seekStaticTarget)\n", files, skipped);
  assert_true(skipped <= 1);
  assert_true(files >= 60);
}

static void steersuite_contents(void **state) {
  (void)state;
  adapt_steer_scenario s;
  adapt_error err;
  if (access(SUITE "/oncoming-obstacle.xml", R_OK) != 0) { skip(); return; }
  assert_true(adapt_steer_load_steersuite(SUITE "/oncoming-obstacle.xml", 1, &s, &err));
  assert_string_equal(s.name, "oncoming-obstacle");
  assert_int_equal(s.agent_count, 2);
  assert_int_equal(s.obstacle_count, 1);
  assert_vec3_near(s.agents[1].start, -1, 0, 10.1, 1e-5);
  assert_vec3_near(s.agents[1].goal, 0, 0, -10, 1e-5);
  assert_near(s.agents[0].radius, 0.5, 1e-6);
  assert_near(s.agents[0].speed, 1.3, 1e-6);
  assert_near(s.obstacles[0].half.x, (1.98 - 0.7) / 2, 1e-5);
  adapt_steer_free(&s);
  assert_true(adapt_steer_load_steersuite(SUITE "/bottleneck-squeeze.xml", 1, &s, &err));
  assert_int_equal(s.agent_count, 1000); /* an agent region, filled from the seed */
  adapt_steer_free(&s);
  assert_true(adapt_steer_load_steersuite(SUITE "/concentric-circles.xml", 1, &s, &err)); /* XML declaration after a comment */
  assert_int_equal(s.agent_count, 20);
  adapt_steer_free(&s);
  /* named by the file (XML names repeat across files); bounds in either order */
  assert_true(adapt_steer_load_steersuite(SUITE "/more/circle-10.xml", 1, &s, &err));
  assert_string_equal(s.name, "circle-10");
  assert_true(s.title[0] != '\0');
  assert_vec3_near(s.bounds_min, -200, 0, -200, 1e-5); /* the file says xmin -100, xmax -200 */
  assert_vec3_near(s.bounds_max, -100, 0, -100, 1e-5);
  adapt_steer_metrics m;
  assert_true(adapt_steer_run(&s, "detour", 1.0f / 60.0f, &m, &err));
  if (m.arrived < m.agents / 2) fail_msg("circle-10 on Detour: %d of %d arrived (the ground missed the agents)", m.arrived, m.agents);
  adapt_steer_free(&s);
}

static void bad_xml_names_its_line(void **state) {
  (void)state;
  char path[] = "/tmp/adapt-steer-XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  const char *text = "<SteerBenchTestCase>\n<agent>\n<radius>0.5</radius>\n</agnet>\n</SteerBenchTestCase>\n";
  assert_true(write(fd, text, strlen(text)) == (ssize_t)strlen(text));
  close(fd);
  adapt_steer_scenario s;
  adapt_error err;
  assert_false(adapt_steer_load_steersuite(path, 1, &s, &err));
  char want[300];
  snprintf(want, sizeof want, "%s:4:", path);
  if (!strstr(err.message, want)) fail_msg("expected '%s' in: %s", want, err.message);
  unlink(path);
  assert_false(adapt_steer_load_steersuite("/nonexistent.xml", 1, &s, &err));
  assert_int_equal(err.status, ADAPT_ERR_IO);
}

static bool load_text(const char *text, adapt_steer_scenario *s, adapt_error *err) {
  char path[] = "/tmp/adapt-steer-form-XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  assert_true(write(fd, text, strlen(text)) == (ssize_t)strlen(text));
  close(fd);
  bool ok = adapt_steer_load_steersuite(path, 1, s, err);
  unlink(path);
  return ok;
}

/* The forms later SteerSuite files use: a <targetDirection> after the
** <targetLocation> (its x, y, z are not the goal: the circle-obstacle files
** sent everyone to the origin, inside the obstacle), <random> beside the
** location, a random start position, and an obstacle region's box size and
** height; goals the runner cannot honour are refused, naming the element. */
static void later_steersuite_forms(void **state) {
  (void)state;
  adapt_steer_scenario s;
  adapt_error err;
  const char *head = "<SteerBenchTestCase><header><worldBounds><xmin>-20</xmin><xmax>20</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-20</zmin><zmax>20</zmax></worldBounds></header>";
  char text[4096];
  snprintf(text, sizeof text, "%s"
           "<obstacleRegion><numObstacles>6</numObstacles><regionBounds><xmin>-15</xmin><xmax>15</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-15</zmin><zmax>-5</zmax></regionBounds>"
           "<obstacleSize>2.5</obstacleSize><obstacleHeight>0.4</obstacleHeight></obstacleRegion>"
           "<agent><initialConditions><radius>0.5</radius><position><x>9</x><y>0</y><z>1</z></position></initialConditions><goalSequence>"
           "<seekStaticTarget><targetLocation><x>-8</x><y>0</y><z>4</z></targetLocation><desiredSpeed>1.1</desiredSpeed>"
           "<targetDirection><x>0</x><y>0</y><z>0</z></targetDirection><flowType></flowType><random>false</random></seekStaticTarget>"
           "<seekStaticTarget><targetLocation><x>0</x><y>0</y><z>0</z></targetLocation><random>true</random></seekStaticTarget>"
           "</goalSequence></agent>"
           "<agent><initialConditions><radius>0.5</radius><position><random>true</random></position></initialConditions><goalSequence>"
           "<seekStaticTarget><targetLocation><x>3</x><y>0</y><z>3</z></targetLocation></seekStaticTarget></goalSequence></agent>"
           "</SteerBenchTestCase>", head);
  if (!load_text(text, &s, &err)) fail_msg("%s", err.message);
  assert_int_equal(s.agent_count, 2);
  assert_int_equal(s.agents[0].goal_count, 2);
  assert_vec3_near(s.agents[0].goals[0], -8, 0, 4, 1e-5);
  assert_true(fabsf(s.agents[0].goals[1].x) > 1e-3f || fabsf(s.agents[0].goals[1].z) > 1e-3f); /* drawn, not (0, 0, 0) */
  assert_true(fabsf(s.agents[1].start.x) > 1e-3f || fabsf(s.agents[1].start.z) > 1e-3f);     /* drawn, not left at 0 */
  assert_true(fabsf(s.agents[1].start.x) <= 20 && fabsf(s.agents[1].start.z) <= 20);
  assert_int_equal(s.obstacle_count, 6);
  for (int i = 0; i < 6; i++) {
    assert_near(s.obstacles[i].half.x, 1.25, 1e-5);
    assert_near(s.obstacles[i].height, 0.4, 1e-5);
  }
  adapt_steer_free(&s);
  /* a box region for a goal (hallway-twoway-2): the agents are placed in
     their <regionBounds>, not in the goal's bounds read after them, and the
     goal is reached on entering the box */
  snprintf(text, sizeof text, "%s<agentRegion><numAgents>5</numAgents><regionBounds><xmin>-15</xmin><xmax>-10</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-2</zmin><zmax>2</zmax></regionBounds>"
           "<initialConditions><radius>0.5</radius></initialConditions><goalSequence><seekAxisAlignedBoxRegion>"
           "<targetLocation><x>12</x><y>0</y><z>1</z></targetLocation><timeDuration>100</timeDuration>"
           "<goalRegionBounds><xmin>10</xmin><xmax>16</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-3</zmin><zmax>3</zmax></goalRegionBounds>"
           "</seekAxisAlignedBoxRegion></goalSequence></agentRegion></SteerBenchTestCase>", head);
  if (!load_text(text, &s, &err)) fail_msg("%s", err.message);
  assert_int_equal(s.agent_count, 5);
  for (int i = 0; i < 5; i++) {
    const adapt_steer_agent *a = &s.agents[i];
    if (a->start.x < -15 || a->start.x > -10) fail_msg("agent %d starts at x %.2f, outside its region", i, (double)a->start.x);
    assert_true(a->in_box[0]);
    assert_near(a->box[0][0], 10, 1e-5);
    assert_near(a->box[0][3], 3, 1e-5);
    assert_vec3_near(a->goals[0], 12, 0, 1, 1e-5);
  }
  adapt_steer_metrics m;
  assert_true(adapt_steer_run(&s, "detour", 1.0f / 60.0f, &m, &err));
  assert_int_equal(m.arrived, 5);
  assert_true(m.path_length < 5 * (22 + 6)); /* they stop on entering the box, not at its point */
  adapt_steer_free(&s);
  /* SteerSuite's own limit: the goals' timeDurations added up, the longest
     sequence's; none when a goal gives none or an absurd one */
  const char *agent = "<agent><initialConditions><radius>0.5</radius><position><x>%d</x><y>0</y><z>0</z></position></initialConditions><goalSequence>"
                      "<seekStaticTarget><targetLocation><x>5</x><y>0</y><z>5</z></targetLocation><timeDuration>%s</timeDuration></seekStaticTarget>"
                      "<seekStaticTarget><targetLocation><x>-5</x><y>0</y><z>5</z></targetLocation><timeDuration>%s</timeDuration></seekStaticTarget></goalSequence></agent>";
  const char *durations[3][4] = {{"100", "200", "50", "20"}, {"100", "3e33", "50", "20"}, {"100", "200", "50", ""}};
  const float want[3] = {300, 0, 0};
  for (int k = 0; k < 3; k++) {
    char a0[1024], a1[1024];
    snprintf(a0, sizeof a0, agent, 0, durations[k][0], durations[k][1]);
    snprintf(a1, sizeof a1, agent, 3, durations[k][2], durations[k][3]);
    snprintf(text, sizeof text, "%s%s%s</SteerBenchTestCase>", head, a0, a1);
    if (!load_text(text, &s, &err)) fail_msg("%s", err.message);
    assert_near(s.steersuite_limit, want[k], 1e-3);
    assert_near(s.time_limit, want[k] > 0 ? want[k] : s.short_limit, 1e-3);
    assert_true(s.short_limit > 30);
    adapt_steer_free(&s);
  }
  const char *goals[] = {"seekDynamicTarget", "fleeDynamicTarget", "idle"};
  for (int g = 0; g < 3; g++) {
    snprintf(text, sizeof text, "%s<agent><initialConditions><radius>0.5</radius><position><x>0</x><y>0</y><z>0</z></position></initialConditions>"
             "<goalSequence>\n<%s><targetName>A</targetName><timeDuration>10</timeDuration></%s></goalSequence></agent></SteerBenchTestCase>", head, goals[g], goals[g]);
    assert_false(load_text(text, &s, &err));
    if (!strstr(err.message, goals[g]) || !strstr(err.message, ":2:")) fail_msg("expected <%s> and its line in: %s", goals[g], err.message);
  }
}

/* Sixty agents down a 10 m hallway to one point by its end wall: they queue
** rather than pack (before the pairwise contact pass with way given by who
** is behind: 107 collisions and 32 agent-seconds inside each other; before
** hold_back, 48 and 3.8), and an agent navigation gave up on in the press
** tries again (before: 58 of 60). */
static void converging_crowd_queues(void **state) {
  (void)state;
  const char *text =
      "<SteerBenchTestCase><header><worldBounds><xmin>-40</xmin><xmax>12</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-6</zmin><zmax>6</zmax></worldBounds></header>"
      "<obstacle><xmin>-40</xmin><xmax>12</xmax><ymin>0</ymin><ymax>1</ymax><zmin>5</zmin><zmax>8</zmax></obstacle>"
      "<obstacle><xmin>-40</xmin><xmax>12</xmax><ymin>0</ymin><ymax>1</ymax><zmin>-8</zmin><zmax>-5</zmax></obstacle>"
      "<obstacle><xmin>10</xmin><xmax>12</xmax><ymin>0</ymin><ymax>1</ymax><zmin>-5</zmin><zmax>5</zmax></obstacle>"
      "<agentRegion><numAgents>60</numAgents><regionBounds><xmin>-38</xmin><xmax>-8</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-4.5</zmin><zmax>4.5</zmax></regionBounds>"
      "<initialConditions><radius>0.5</radius></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>8</x><y>0</y><z>0</z></targetLocation><desiredSpeed>1.3</desiredSpeed></seekStaticTarget></goalSequence></agentRegion>"
      "</SteerBenchTestCase>";
  adapt_steer_scenario s;
  adapt_error err;
  if (!load_text(text, &s, &err)) fail_msg("%s", err.message);
  adapt_steer_metrics m;
  assert_true(adapt_steer_run(&s, "detour", 1.0f / 60.0f, &m, &err));
  print_message("converging crowd: %d/%d arrived, %d collisions, %.2f agent-s in contact, %d retries\n", m.arrived, m.agents, m.collisions,
                (double)m.collision_time, m.retries);
  assert_int_equal(m.arrived, 60);
  assert_true(m.collision_time < 1.0f);
  assert_true(m.collisions <= 5);
  assert_int_equal(m.obstacle_collisions, 0);
  adapt_steer_free(&s);
}

/* Two sent to one point from either side (SteerSuite's oncoming-trick):
** neither can get within its radius while the other holds the point, and
** on the local backend they circled each other round it for the whole
** 1000 s; as near as each gets is arrival, and the first leaves. */
static void one_point_from_either_side(void **state) {
  (void)state;
  const char *text =
      "<SteerBenchTestCase><header><worldBounds><xmin>-20</xmin><xmax>20</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-20</zmin><zmax>20</zmax></worldBounds></header>"
      "<agent><initialConditions><radius>0.5</radius><position><x>-1.5</x><y>0</y><z>-10</z></position></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>-1.5</x><y>0</y><z>0</z></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>100</timeDuration></seekStaticTarget></goalSequence></agent>"
      "<agent><initialConditions><radius>0.5</radius><position><x>-1.5</x><y>0</y><z>10</z></position></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>-1.5</x><y>0</y><z>0</z></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>100</timeDuration></seekStaticTarget></goalSequence></agent>"
      "</SteerBenchTestCase>";
  adapt_steer_scenario s;
  adapt_error err;
  if (!load_text(text, &s, &err)) fail_msg("%s", err.message);
  const char *backends[2] = {"detour", "local"};
  for (int b = 0; b < 2; b++) {
    adapt_steer_metrics m;
    assert_true(adapt_steer_run(&s, backends[b], 1.0f / 60.0f, &m, &err));
    print_message("%-6s one point from either side: %d/2 arrived by %.1f s\n", backends[b], m.arrived, (double)m.completion_time);
    assert_int_equal(m.arrived, 2);
    assert_int_equal(m.collisions, 0);
    assert_true(m.completion_time < 30);
  }
  adapt_steer_free(&s);
}

/* SteerSuite's semantics: a goal sequence visited in order, and six agents
** arriving at one goal (the first there leaves, as in SteerSuite; the rest
** reach it, or stand beside it when it is held). */
static void goal_sequences_and_removal(void **state) {
  (void)state;
  char path[] = "/tmp/adapt-steer-seq-XXXXXX";
  int fd = mkstemp(path);
  assert_true(fd >= 0);
  const char *text =
      "<SteerBenchTestCase xmlns=\"http://www.magix.ucla.edu/steerbench\">"
      "<header><worldBounds><xmin>-10</xmin><xmax>10</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-10</zmin><zmax>10</zmax></worldBounds></header>"
      "<agent><initialConditions><radius>0.4</radius><position><x>-6</x><y>0</y><z>0</z></position></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>0</x><y>0</y><z>5</z></targetLocation></seekStaticTarget>"
      "<seekStaticTarget><targetLocation><x>6</x><y>0</y><z>0</z></targetLocation></seekStaticTarget></goalSequence></agent>"
      "<agent><initialConditions><radius>0.4</radius><position><x>-6</x><y>0</y><z>-3</z></position></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>6</x><y>0</y><z>0</z></targetLocation></seekStaticTarget></goalSequence></agent>"
      /* five more for the same goal: each leaves it once there, so all arrive */
      "<agentRegion><numAgents>5</numAgents><regionBounds><xmin>-9</xmin><xmax>-5</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-9</zmin><zmax>-6</zmax></regionBounds>"
      "<initialConditions><radius>0.4</radius></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>6</x><y>0</y><z>0</z></targetLocation></seekStaticTarget></goalSequence></agentRegion>"
      "</SteerBenchTestCase>";
  assert_true(write(fd, text, strlen(text)) == (ssize_t)strlen(text));
  close(fd);
  adapt_steer_scenario s;
  adapt_error err;
  if (!adapt_steer_load_steersuite(path, 1, &s, &err)) fail_msg("%s", err.message);
  unlink(path);
  assert_int_equal(s.agents[0].goal_count, 2);
  assert_vec3_near(s.agents[0].goals[0], 0, 0, 5, 1e-5);
  assert_vec3_near(s.agents[0].goals[1], 6, 0, 0, 1e-5);
  assert_int_equal(s.agents[1].goal_count, 1);
  assert_int_equal(s.agent_count, 7);
  assert_true(s.time_limit > 3 * (sqrtf(61) * 2) / 1.3f + 30 - 0.01); /* 3x the longest walk at 1.3 m/s + 30 s */
  const char *backends[2] = {"detour", "local"};
  for (int b = 0; b < 2; b++) {
    adapt_steer_metrics m;
    assert_true(adapt_steer_run(&s, backends[b], 1.0f / 60.0f, &m, &err));
    print_message("%-6s goal sequence: arrived %d/%d in %.1f s, path %.1f m\n", backends[b], m.arrived, m.agents, (double)m.completion_time, (double)m.path_length);
    assert_int_equal(m.arrived, 7);
    assert_true(m.path_length > 2 * sqrtf(61) + 12 + 5 * 12 - 3); /* the first agent went by (0, 5) */
  }
  adapt_steer_free(&s);
}

/* Agent emitters (SteerSuite's <agentEmitter>): an emitter's next agent
** starts when the last has finished, on a start no body covers, the
** emitter waiting longest first; two on one spot take turns (first come
** first served: in file order, the first took every turn and the second
** never emitted) and never start on top of each other (emitted at once,
** 30+ collisions); the last agents start only while the run leaves them
** their time, so every emitted agent arrives. */
static void emitters_take_turns(void **state) {
  (void)state;
  const char *emitter =
      "<agentEmitter><name>E</name><initialConditions><radius>0.3</radius><position><x>0</x><y>%d</y><z>0</z></position></initialConditions><goalSequence>"
      "<seekStaticTarget><targetLocation><x>0.5</x><y>0</y><z>0</z></targetLocation><desiredSpeed>1.3</desiredSpeed><timeDuration>20</timeDuration></seekStaticTarget>"
      "</goalSequence></agentEmitter>";
  char e0[1024], e1[1024], text[4096];
  snprintf(e0, sizeof e0, emitter, 0);
  snprintf(e1, sizeof e1, emitter, 3); /* y is height: the same spot on the ground */
  snprintf(text, sizeof text,
           "<SteerBenchTestCase><header><worldBounds><xmin>-10</xmin><xmax>10</xmax><ymin>0</ymin><ymax>0</ymax><zmin>-10</zmin><zmax>10</zmax></worldBounds></header>"
           "%s%s</SteerBenchTestCase>", e0, e1);
  adapt_steer_scenario s;
  adapt_error err;
  if (!load_text(text, &s, &err)) fail_msg("%s", err.message);
  assert_int_equal(s.agent_count, 2);
  assert_true(s.agents[0].emitter && s.agents[1].emitter);
  assert_near(s.time_limit, 20, 1e-4);
  s.time_limit = 40; /* 40 s, an agent's own limit 31.2 s: agents start in the first 8.8 s */
  const char *backends[2] = {"detour", "local"};
  for (int b = 0; b < 2; b++) {
    adapt_steer_metrics m;
    assert_true(adapt_steer_run(&s, backends[b], 1.0f / 60.0f, &m, &err));
    print_message("%-6s two emitters on one spot: %d agents, %d arrived, %d collisions, done at %.1f s, longest wait to start %.2f s\n", backends[b], m.agents,
                  m.arrived, m.collisions, (double)m.completion_time, (double)m.emit_wait);
    assert_true(m.agents >= 6);
    assert_true(m.emit_wait > 0.1f); /* one waits for the other's agent to leave the spot */
    assert_true(m.emit_wait < 1.0f); /* and neither waits long: they take turns */
    assert_int_equal(m.arrived, m.agents);
    assert_int_equal(m.collisions, 0);
    assert_true(m.completion_time < 12);
  }
  adapt_steer_free(&s);
}

static void standard_scenarios_run(void **state) {
  (void)state;
  const char *backends[2] = {"detour", "local"};
  for (int b = 0; b < 2; b++) {
    /* both backends: the perfectly symmetric circle of 20 (the local backend
       packed it into a ring no one left, 0/20, before its jam rule) */
    const char *names[3] = {"oncoming", "crossing", "circle"};
    for (int k = 0; k < 3; k++) {
      adapt_steer_scenario s;
      adapt_error err;
      assert_true(adapt_steer_builtin(names[k], 20, 1, &s, &err));
      adapt_steer_metrics m;
      if (!adapt_steer_run(&s, backends[b], 1.0f / 60.0f, &m, &err)) fail_msg("%s", err.message);
      print_message("%-6s %-9s arrived %d/%d in %.1f s, %d collisions, composite %.2f\n", backends[b], names[k], m.arrived, m.agents,
                    (double)m.completion_time, m.collisions, (double)m.composite);
      assert_int_equal(m.arrived, m.agents);
      assert_int_equal(m.collisions, 0);
      assert_true(m.path_length > 0 && m.energy > 0);
      adapt_steer_free(&s);
    }
  }
  /* a head-on meeting in a 1.2 m door, two each way: one side gives way;
     the local backend finds the door through the wall's corners (before its
     planner one agent of each side stood at the wall: 1/2, 3/4) */
  for (int b = 0; b < 2; b++) {
    const char *doors[2] = {"doorway", "doorway_two_way"};
    for (int k = 0; k < 2; k++) {
      adapt_steer_scenario d;
      adapt_error e;
      assert_true(adapt_steer_builtin(doors[k], 0, 1, &d, &e));
      adapt_steer_metrics m;
      assert_true(adapt_steer_run(&d, backends[b], 1.0f / 60.0f, &m, &e));
      print_message("%-6s %s arrived %d/%d in %.1f s, %d collisions\n", backends[b], doors[k], m.arrived, m.agents, (double)m.completion_time, m.collisions);
      assert_int_equal(m.arrived, m.agents);
      assert_int_equal(m.collisions, 0);
      adapt_steer_free(&d);
    }
  }
  adapt_steer_scenario s;
  adapt_error err;
  assert_false(adapt_steer_builtin("conga", 0, 1, &s, &err));
  assert_non_null(strstr(err.message, "no standard scenario named 'conga'"));
  assert_true(adapt_steer_builtin("oncoming", 0, 1, &s, &err));
  adapt_steer_metrics m;
  assert_false(adapt_steer_run(&s, "teleport", 0, &m, &err));
  adapt_steer_free(&s);
}

int main(void) {
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(every_steersuite_case_loads),
    cmocka_unit_test(steersuite_contents),
    cmocka_unit_test(bad_xml_names_its_line),
    cmocka_unit_test(later_steersuite_forms),
    cmocka_unit_test(goal_sequences_and_removal),
    cmocka_unit_test(converging_crowd_queues),
    cmocka_unit_test(one_point_from_either_side),
    cmocka_unit_test(emitters_take_turns),
    cmocka_unit_test(standard_scenarios_run),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
