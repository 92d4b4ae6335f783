/* cyclone_controller: an Eclipse Cyclone DDS participant in the controller's seat, written
 * in C against the types Cyclone's idlc generates from every .idl file in idl/ at build
 * time, sharing no code with ours. It reads rt/evtol/sensors and answers every
 * SensorSample at once with an rt/evtol/actuators ActuatorCommand for that frame
 * (answers_frame = frame, sim_time_ns copied, armed, controller "cyclone_controller"),
 * by the lockstep rule of idl/README.md (lockstep.h) and the echo controller's law
 * (climb_law.h). The command's sizes come from the command line; the sim refuses a command
 * whose sizes are not its aircraft's.
 *
 *   cyclone_controller --rotors N --tilts N --surfaces N [--domain D] [--vehicle ID]
 *       [--rotor-speed RADPS] [--collective-deg DEG] [--climb-to M]
 *       [--frames-then-exit N] [--wall-s S]
 *
 * CYCLONEDDS_URI must name tests/peers/cyclone/loopback.xml (loopback only, no multicast).
 * Exit codes: 0 done, 1 DDS failure, 2 bad command line or no configuration. */

#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "actuator_command.h"
#include "climb_law.h"
#include "cyclone_peer.h"
#include "lockstep.h"
#include "sensor_sample.h"

#define PROG "cyclone_controller"
#define CONTROLLER_NAME "cyclone_controller"
#define MAX_ACTUATORS 64

static char controller_name[] = CONTROLLER_NAME;

typedef struct options {
  long domain;
  long vehicle;
  long rotors, tilts, surfaces;  /* -1 until given: each is required */
  climb_law_params law;
  long frames_then_exit;         /* -1: never */
  double wall_s;                 /* 0: no limit */
} options;

static void usage(FILE* f) {
  fprintf(f,
          "usage: " PROG " --rotors N --tilts N --surfaces N [options]\n"
          "A Cyclone DDS controller: answers every rt/evtol/sensors SensorSample with an rt/evtol/actuators\n"
          "ActuatorCommand for its frame, every rotor at one speed and one collective,\n"
          "collective = base + clamp(0.02 (target - h) - 0.03 climb_rate, +-0.05 rad) with --climb-to\n"
          "(h above the first barometer sample's pressure altitude), else base.\n"
          "  --rotors N            rotor_speed_radps and rotor_collective_rad entries (the aircraft's rotors)\n"
          "  --tilts N             tilt_rad entries (the aircraft's nacelles)\n"
          "  --surfaces N          surface_deflection_rad entries (the aircraft's control surfaces)\n"
          "  --domain D            DDS domain (default 0)\n"
          "  --vehicle ID          vehicle_id to answer (default 1)\n"
          "  --rotor-speed RADPS   every rotor's speed (default 100)\n"
          "  --collective-deg DEG  the base collective (default 0)\n"
          "  --climb-to M          hold this height above the start (default: no altitude hold)\n"
          "  --frames-then-exit N  exit after answering frame N-1, the last of an N-frame run\n"
          "  --wall-s S            exit after S seconds of wall time (default 0: at SIGINT/SIGTERM)\n"
          "  --help                this text\n"
          "CYCLONEDDS_URI must name the loopback configuration (tests/peers/cyclone/loopback.xml).\n"
          "Exit codes: 0 done, 1 DDS failure, 2 bad command line or no configuration.\n");
}

static bool parse_options(int argc, char** argv, options* o, bool* help) {
  enum { O_ROTORS = 1, O_TILTS, O_SURFACES, O_DOMAIN, O_VEHICLE, O_SPEED, O_COLL, O_CLIMB, O_FRAMES, O_WALL, O_HELP };
  static const struct option longopts[] = {
      {"rotors", required_argument, NULL, O_ROTORS},       {"tilts", required_argument, NULL, O_TILTS},
      {"surfaces", required_argument, NULL, O_SURFACES},   {"domain", required_argument, NULL, O_DOMAIN},
      {"vehicle", required_argument, NULL, O_VEHICLE},     {"rotor-speed", required_argument, NULL, O_SPEED},
      {"collective-deg", required_argument, NULL, O_COLL}, {"climb-to", required_argument, NULL, O_CLIMB},
      {"frames-then-exit", required_argument, NULL, O_FRAMES}, {"wall-s", required_argument, NULL, O_WALL},
      {"help", no_argument, NULL, O_HELP},                 {NULL, 0, NULL, 0}};
  *o = (options){.domain = 0, .vehicle = 1, .rotors = -1, .tilts = -1, .surfaces = -1,
                 .law = {.rotor_speed_radps = 100.0, .collective_deg = 0.0, .climb_to_m = NAN},
                 .frames_then_exit = -1, .wall_s = 0.0};
  *help = false;
  opterr = 0;
  int c;
  while ((c = getopt_long(argc, argv, ":", longopts, NULL)) != -1) {
    bool ok = true;
    switch (c) {
      case O_ROTORS: ok = peer_parse_long(PROG, "--rotors", optarg, 0, MAX_ACTUATORS, &o->rotors); break;
      case O_TILTS: ok = peer_parse_long(PROG, "--tilts", optarg, 0, MAX_ACTUATORS, &o->tilts); break;
      case O_SURFACES: ok = peer_parse_long(PROG, "--surfaces", optarg, 0, MAX_ACTUATORS, &o->surfaces); break;
      case O_DOMAIN: ok = peer_parse_long(PROG, "--domain", optarg, 0, 232, &o->domain); break;
      case O_VEHICLE: ok = peer_parse_long(PROG, "--vehicle", optarg, 0, 4294967295L, &o->vehicle); break;
      case O_SPEED:
        ok = peer_parse_double(PROG, "--rotor-speed", optarg, &o->law.rotor_speed_radps);
        if (ok && o->law.rotor_speed_radps < 0.0) {
          fprintf(stderr, PROG ": --rotor-speed: expected a speed >= 0 rad/s, got '%s'\n", optarg);
          ok = false;
        }
        break;
      case O_COLL: ok = peer_parse_double(PROG, "--collective-deg", optarg, &o->law.collective_deg); break;
      case O_CLIMB: ok = peer_parse_double(PROG, "--climb-to", optarg, &o->law.climb_to_m); break;
      case O_FRAMES: ok = peer_parse_long(PROG, "--frames-then-exit", optarg, 1, LONG_MAX, &o->frames_then_exit); break;
      case O_WALL:
        ok = peer_parse_double(PROG, "--wall-s", optarg, &o->wall_s);
        if (ok && o->wall_s < 0.0) {
          fprintf(stderr, PROG ": --wall-s: expected seconds >= 0, got '%s'\n", optarg);
          ok = false;
        }
        break;
      case O_HELP: *help = true; return true;
      case ':':
        fprintf(stderr, PROG ": %s needs a value (see --help)\n", argv[optind - 1]);
        return false;
      default:
        fprintf(stderr, PROG ": unknown option '%s' (see --help)\n", argv[optind - 1]);
        return false;
    }
    if (!ok) return false;
  }
  if (optind < argc) {
    fprintf(stderr, PROG ": unexpected argument '%s' (see --help)\n", argv[optind]);
    return false;
  }
  const char* missing = o->rotors < 0 ? "--rotors" : o->tilts < 0 ? "--tilts" : o->surfaces < 0 ? "--surfaces" : NULL;
  if (missing) {
    fprintf(stderr, PROG ": %s is required: the command's sizes are the aircraft's (see --help)\n", missing);
    return false;
  }
  return true;
}

/* The command kept for the frame last answered, its sequences in fixed arrays. */
typedef struct controller {
  const options* o;
  climb_law_state law;
  lockstep_responder lockstep;
  double speed[MAX_ACTUATORS], collective[MAX_ACTUATORS], tilt[MAX_ACTUATORS], surface[MAX_ACTUATORS];
  evtol_msgs_msg_ActuatorCommand cmd;
  unsigned long answers, restarts;
} controller;

static dds_sequence_double sequence_of(double* buffer, long n) {
  return (dds_sequence_double){._maximum = (uint32_t)n, ._length = (uint32_t)n, ._buffer = buffer, ._release = false};
}

static void controller_init(controller* c, const options* o) {
  memset(c, 0, sizeof *c);
  c->o = o;
  c->cmd.vehicle_id = (uint32_t)o->vehicle;
  c->cmd.rotor_speed_radps = sequence_of(c->speed, o->rotors);
  c->cmd.rotor_collective_rad = sequence_of(c->collective, o->rotors);
  c->cmd.tilt_rad = sequence_of(c->tilt, o->tilts);
  c->cmd.surface_deflection_rad = sequence_of(c->surface, o->surfaces);
  c->cmd.armed = true;
  c->cmd.flight_mode = evtol_msgs_msg_FLIGHT_MODE_UNKNOWN;
  c->cmd.controller = controller_name;
}

/* One control cycle: the command for sample s (tilts and surfaces stay at 0). */
static void controller_cycle(controller* c, const evtol_msgs_msg_SensorSample* s) {
  const double coll = climb_law_collective(&c->o->law, &c->law, s->new_mask, s->pressure_altitude_m,
                                           s->gnss_vel_ned_mps.z);
  for (long i = 0; i < c->o->rotors; ++i) {
    c->speed[i] = c->o->law.rotor_speed_radps;
    c->collective[i] = coll;
  }
  c->cmd.answers_frame = s->frame;
  c->cmd.sim_time_ns = s->sim_time_ns;
}

/* The answer to sample s by the lockstep rule; false if the write failed. */
static bool controller_answer(controller* c, dds_entity_t writer, const evtol_msgs_msg_SensorSample* s) {
  switch (lockstep_classify(&c->lockstep, s->frame)) {
    case LOCKSTEP_REPEAT: break;
    case LOCKSTEP_RESTART:
      fprintf(stderr, PROG ": frame %llu after %llu: the sim was reset, starting over\n",
              (unsigned long long)s->frame, (unsigned long long)c->lockstep.frame);
      climb_law_restart(&c->law);
      ++c->restarts;
      /* fall through */
    case LOCKSTEP_CYCLE:
      controller_cycle(c, s);
      lockstep_answered(&c->lockstep, s->frame);
      break;
  }
  const dds_return_t rc = dds_write(writer, &c->cmd);
  if (rc != DDS_RETCODE_OK) {
    fprintf(stderr, PROG ": writing the command for frame %llu failed: %s\n", (unsigned long long)s->frame,
            dds_strretcode(rc));
    return false;
  }
  ++c->answers;
  return true;
}

static int run(const options* o) {
  int exit_code = PEER_EXIT_OK;
  const dds_entity_t pp = peer_create_participant(PROG, o->domain, CONTROLLER_NAME);
  if (pp < 0) return PEER_EXIT_DDS;
  const dds_entity_t sensors_topic =
      dds_create_topic(pp, &evtol_msgs_msg_SensorSample_desc, PEER_SENSORS_TOPIC, NULL, NULL);
  const dds_entity_t actuators_topic =
      dds_create_topic(pp, &evtol_msgs_msg_ActuatorCommand_desc, PEER_ACTUATORS_TOPIC, NULL, NULL);
  dds_qos_t* wq = peer_command_writer_qos();
  dds_qos_t* rq = peer_best_effort_reader_qos(1);
  const dds_entity_t writer = actuators_topic < 0 ? actuators_topic : dds_create_writer(pp, actuators_topic, wq, NULL);
  const dds_entity_t reader = sensors_topic < 0 ? sensors_topic : dds_create_reader(pp, sensors_topic, rq, NULL);
  dds_delete_qos(wq);
  dds_delete_qos(rq);
  const dds_entity_t ws = dds_create_waitset(pp);
  const dds_entity_t rd_cond = reader < 0 ? reader : dds_create_readcondition(reader, DDS_ANY_STATE);
  if (writer < 0 || reader < 0 || ws < 0 || rd_cond < 0 || dds_waitset_attach(ws, rd_cond, 0) != DDS_RETCODE_OK) {
    fprintf(stderr, PROG ": cannot create the topics, writer, reader or waitset: %s\n",
            dds_strretcode(writer < 0 ? writer : reader < 0 ? reader : ws < 0 ? ws : rd_cond));
    dds_delete(pp);
    return PEER_EXIT_DDS;
  }
  fprintf(stderr, PROG ": domain %ld, %ld rotors, %ld tilts, %ld surfaces, rotor speed %g rad/s, collective %g deg%s\n",
          o->domain, o->rotors, o->tilts, o->surfaces, o->law.rotor_speed_radps, o->law.collective_deg,
          isnan(o->law.climb_to_m) ? "" : ", altitude hold");

  controller c;
  controller_init(&c, o);
  const double t0 = peer_monotonic_s();
  bool done = false;
  while (!done && !peer_stop_requested()) {
    if (o->wall_s > 0.0 && peer_monotonic_s() - t0 > o->wall_s) {
      fprintf(stderr, PROG ": wall-time limit reached\n");
      break;
    }
    (void)dds_waitset_wait(ws, NULL, 0, DDS_MSECS(50));
    /* Samples are taken and answered on this one thread, so a sample is always answered
       before the next is taken (the ordering lockstep relies on). */
    for (;;) {
      evtol_msgs_msg_SensorSample sample;
      void* ptrs[1] = {&sample};
      dds_sample_info_t info;
      const dds_return_t n = dds_take(reader, ptrs, &info, 1, 1);
      if (n < 0) {
        fprintf(stderr, PROG ": take failed: %s\n", dds_strretcode(n));
        exit_code = PEER_EXIT_DDS;
        done = true;
        break;
      }
      if (n == 0) break;
      if (!info.valid_data || sample.vehicle_id != (uint32_t)o->vehicle) continue;
      if (!controller_answer(&c, writer, &sample)) {
        exit_code = PEER_EXIT_DDS;
        done = true;
        break;
      }
      if (o->frames_then_exit > 0 && sample.frame + 1 >= (uint64_t)o->frames_then_exit) {
        fprintf(stderr, PROG ": answered frame %llu, the last of %ld\n", (unsigned long long)sample.frame,
                o->frames_then_exit);
        done = true;
        break;
      }
    }
  }
  /* Let the reliable commands reach the sim before the participant goes. */
  (void)dds_wait_for_acks(writer, DDS_SECS(3));
  fprintf(stderr, PROG ": %lu answers, last frame %llu, %lu restarts\n", c.answers,
          (unsigned long long)c.lockstep.frame, c.restarts);
  dds_delete(pp);
  return exit_code;
}

int main(int argc, char** argv) {
  options o;
  bool help = false;
  if (!parse_options(argc, argv, &o, &help)) return PEER_EXIT_USAGE;
  if (help) {
    usage(stdout);
    return PEER_EXIT_OK;
  }
  if (!peer_config_present(PROG)) return PEER_EXIT_USAGE;
  peer_catch_stop_signals();
  return run(&o);
}
