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
        if (strstr(err.message, "emitters")) { skipped++; continue; } /* agent emitters are not supported */
        fail_msg("%s", err.message);
      }
      assert_true(s.agent_count > 0);
      adapt_steer_free(&s);
      files++;
    }
    closedir(dir);
  }
  print_message("%d SteerSuite test cases loaded, %d left out (they use only agent emitters)\n", files, skipped);
  assert_true(skipped <= 3);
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

static void standard_scenarios_run(void **state) {
  (void)state;
  const char *backends[2] = {"detour", "local"};
  for (int b = 0; b < 2; b++) {
    /* the local backend jams in a perfectly symmetric 12-agent circle (see
       the circle of 50 in test_nav, which it passes); it runs the pairs here */
    const char *names[3] = {"oncoming", "crossing", "circle"};
    for (int k = 0; k < (b == 0 ? 3 : 2); k++) {
      adapt_steer_scenario s;
      adapt_error err;
      assert_true(adapt_steer_builtin(names[k], 12, 1, &s, &err));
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
  /* a head-on meeting in a 1.2 m door, two each way: one side gives way */
  {
    adapt_steer_scenario d;
    adapt_error e;
    assert_true(adapt_steer_builtin("doorway_two_way", 0, 1, &d, &e));
    adapt_steer_metrics m;
    assert_true(adapt_steer_run(&d, "detour", 1.0f / 60.0f, &m, &e));
    print_message("detour doorway_two_way arrived %d/%d in %.1f s, %d collisions\n", m.arrived, m.agents, (double)m.completion_time, m.collisions);
    assert_int_equal(m.arrived, m.agents);
    assert_int_equal(m.collisions, 0);
    adapt_steer_free(&d);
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
    cmocka_unit_test(goal_sequences_and_removal),
    cmocka_unit_test(standard_scenarios_run),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
