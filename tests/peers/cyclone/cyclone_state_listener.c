/* cyclone_state_listener: an Eclipse Cyclone DDS reader of rt/evtol/state (VehicleState,
 * types from Cyclone's idlc on every .idl file in idl/, none of our code). It writes one
 * CSV line per sample it receives, every number with 17 significant digits (%.17g reads
 * back as the same double), so a test compares what crossed the wire with the sim's state
 * log:
 *
 *   frame,sim_time_ns,n_m,e_m,d_m,latitude_deg,longitude_deg,altitude_msl_m,
 *   qw,qx,qy,qz,roll_rad,pitch_rad,yaw_rad,vn_mps,ve_mps,vd_mps,u_mps,v_mps,w_mps,
 *   p_radps,q_radps,r_radps,weight_on_wheels
 *
 * (position NED from the scenario origin, q_ned_body Hamilton w first, Euler 3-2-1,
 * velocity NED and body FRD, body rates FRD: idl/vehicle_state.idl.)
 *
 *   cyclone_state_listener [--domain D] [--vehicle ID] [--out FILE] [--frames-then-exit N] [--wall-s S]
 *
 * It stops when the state writers it matched have all gone (the sim ended), after frame
 * N-1 with --frames-then-exit N, at --wall-s, or at SIGINT/SIGTERM.
 * CYCLONEDDS_URI must name tests/peers/cyclone/loopback.xml (loopback only, no multicast).
 * Exit codes: 0 done, 1 DDS or output failure, 2 bad command line or no configuration. */

#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cyclone_peer.h"
#include "vehicle_state.h"

#define PROG "cyclone_state_listener"
#define TAKE_MAX 16

typedef struct options {
  long domain;
  long vehicle;
  const char* out;         /* NULL: stdout */
  long frames_then_exit;   /* -1: never */
  double wall_s;           /* 0: no limit */
} options;

static void usage(FILE* f) {
  fprintf(f,
          "usage: " PROG " [options]\n"
          "A Cyclone DDS reader of rt/evtol/state: one CSV line per VehicleState received (frame, sim time,\n"
          "position NED, geodetic position, quaternion, Euler angles, velocity NED and body, body rates, weight on\n"
          "wheels), numbers with 17 significant digits. It stops when the state writers it matched have gone.\n"
          "  --domain D            DDS domain (default 0)\n"
          "  --vehicle ID          only this vehicle_id (default 1)\n"
          "  --out FILE            write the CSV here (default stdout)\n"
          "  --frames-then-exit N  exit after frame N-1, the last of an N-frame run\n"
          "  --wall-s S            exit after S seconds of wall time (default 0: no limit)\n"
          "  --help                this text\n"
          "CYCLONEDDS_URI must name the loopback configuration (tests/peers/cyclone/loopback.xml).\n"
          "Exit codes: 0 done, 1 DDS or output failure, 2 bad command line or no configuration.\n");
}

static bool parse_options(int argc, char** argv, options* o, bool* help) {
  enum { O_DOMAIN = 1, O_VEHICLE, O_OUT, O_FRAMES, O_WALL, O_HELP };
  static const struct option longopts[] = {
      {"domain", required_argument, NULL, O_DOMAIN}, {"vehicle", required_argument, NULL, O_VEHICLE},
      {"out", required_argument, NULL, O_OUT},       {"frames-then-exit", required_argument, NULL, O_FRAMES},
      {"wall-s", required_argument, NULL, O_WALL},   {"help", no_argument, NULL, O_HELP},
      {NULL, 0, NULL, 0}};
  *o = (options){.domain = 0, .vehicle = 1, .out = NULL, .frames_then_exit = -1, .wall_s = 0.0};
  *help = false;
  opterr = 0;
  int c;
  while ((c = getopt_long(argc, argv, ":", longopts, NULL)) != -1) {
    bool ok = true;
    switch (c) {
      case O_DOMAIN: ok = peer_parse_long(PROG, "--domain", optarg, 0, 232, &o->domain); break;
      case O_VEHICLE: ok = peer_parse_long(PROG, "--vehicle", optarg, 0, 4294967295L, &o->vehicle); break;
      case O_OUT:
        if (optarg[0] == '\0') {
          fprintf(stderr, PROG ": --out: expected a file name, got ''\n");
          ok = false;
        }
        o->out = optarg;
        break;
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
  return true;
}

static void write_header(FILE* f) {
  fputs("frame,sim_time_ns,n_m,e_m,d_m,latitude_deg,longitude_deg,altitude_msl_m,qw,qx,qy,qz,roll_rad,pitch_rad,"
        "yaw_rad,vn_mps,ve_mps,vd_mps,u_mps,v_mps,w_mps,p_radps,q_radps,r_radps,weight_on_wheels\n",
        f);
}

static void write_row(FILE* f, const evtol_msgs_msg_VehicleState* s) {
  const double v[] = {s->position_ned_m.x,   s->position_ned_m.y,   s->position_ned_m.z,   s->latitude_deg,
                      s->longitude_deg,      s->altitude_msl_m,     s->q_ned_body.w,       s->q_ned_body.x,
                      s->q_ned_body.y,       s->q_ned_body.z,       s->roll_rad,           s->pitch_rad,
                      s->yaw_rad,            s->vel_ned_mps.x,      s->vel_ned_mps.y,      s->vel_ned_mps.z,
                      s->vel_body_mps.x,     s->vel_body_mps.y,     s->vel_body_mps.z,     s->omega_body_radps.x,
                      s->omega_body_radps.y, s->omega_body_radps.z};
  fprintf(f, "%llu,%lld", (unsigned long long)s->frame, (long long)s->sim_time_ns);
  for (size_t i = 0; i < sizeof v / sizeof v[0]; ++i) fprintf(f, ",%.17g", v[i]);
  fprintf(f, ",%d\n", s->weight_on_wheels ? 1 : 0);
}

/* Takes and writes out every sample waiting. Returns false if a take failed; sets *last
   once frame N-1 of --frames-then-exit N has come. */
static bool drain(dds_entity_t reader, const options* o, FILE* out, unsigned long* rows, bool* last) {
  for (;;) {
    void* ptrs[TAKE_MAX] = {NULL};  /* NULL: Cyclone lends the samples (they hold sequences) */
    dds_sample_info_t infos[TAKE_MAX];
    const dds_return_t n = dds_take(reader, ptrs, infos, TAKE_MAX, TAKE_MAX);
    if (n < 0) {
      fprintf(stderr, PROG ": take failed: %s\n", dds_strretcode(n));
      return false;
    }
    for (dds_return_t i = 0; i < n; ++i) {
      const evtol_msgs_msg_VehicleState* s = ptrs[i];
      if (!infos[i].valid_data || s->vehicle_id != (uint32_t)o->vehicle) continue;
      write_row(out, s);
      ++*rows;
      if (o->frames_then_exit > 0 && s->frame + 1 >= (uint64_t)o->frames_then_exit) *last = true;
    }
    if (n > 0) (void)dds_return_loan(reader, ptrs, n);
    if (n < TAKE_MAX) return true;
  }
}

static int run(const options* o, FILE* out) {
  const dds_entity_t pp = peer_create_participant(PROG, o->domain, PROG);
  if (pp < 0) return PEER_EXIT_DDS;
  const dds_entity_t topic = dds_create_topic(pp, &evtol_msgs_msg_VehicleState_desc, PEER_STATE_TOPIC, NULL, NULL);
  /* Keep all: samples wait here, none replaced, while the previous ones are written out. */
  dds_qos_t* rq = peer_best_effort_reader_qos(0);
  const dds_entity_t reader = topic < 0 ? topic : dds_create_reader(pp, topic, rq, NULL);
  dds_delete_qos(rq);
  const dds_entity_t ws = dds_create_waitset(pp);
  const dds_entity_t rd_cond = reader < 0 ? reader : dds_create_readcondition(reader, DDS_ANY_STATE);
  if (reader < 0 || ws < 0 || rd_cond < 0 || dds_waitset_attach(ws, rd_cond, 0) != DDS_RETCODE_OK) {
    fprintf(stderr, PROG ": cannot create the topic, reader or waitset: %s\n",
            dds_strretcode(reader < 0 ? reader : ws < 0 ? ws : rd_cond));
    dds_delete(pp);
    return PEER_EXIT_DDS;
  }
  write_header(out);
  int exit_code = PEER_EXIT_OK;
  unsigned long rows = 0;
  bool matched_once = false, done = false;
  const double t0 = peer_monotonic_s();
  while (!done && !peer_stop_requested()) {
    if (o->wall_s > 0.0 && peer_monotonic_s() - t0 > o->wall_s) {
      fprintf(stderr, PROG ": wall-time limit reached\n");
      break;
    }
    (void)dds_waitset_wait(ws, NULL, 0, DDS_MSECS(50));
    /* The writers' count first, then the samples: whatever they sent before going is in. */
    dds_subscription_matched_status_t st;
    bool gone = false;
    if (dds_get_subscription_matched_status(reader, &st) == DDS_RETCODE_OK) {
      if (st.current_count > 0) matched_once = true;
      gone = matched_once && st.current_count == 0;
    }
    if (!drain(reader, o, out, &rows, &done)) {
      exit_code = PEER_EXIT_DDS;
      break;
    }
    if (fflush(out) != 0 || ferror(out)) {
      fprintf(stderr, PROG ": writing the CSV failed: %s\n", strerror(errno));
      exit_code = PEER_EXIT_DDS;
      break;
    }
    if (gone) {
      fprintf(stderr, PROG ": the state writers have gone\n");
      done = true;
    }
  }
  fprintf(stderr, PROG ": %lu samples\n", rows);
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
  FILE* out = stdout;
  if (o.out) {
    out = fopen(o.out, "w");
    if (!out) {
      fprintf(stderr, PROG ": --out: cannot write '%s': %s\n", o.out, strerror(errno));
      return PEER_EXIT_USAGE;
    }
  }
  peer_catch_stop_signals();
  const int rc = run(&o, out);
  if (out != stdout && fclose(out) != 0 && rc == PEER_EXIT_OK) {
    fprintf(stderr, PROG ": closing '%s' failed: %s\n", o.out, strerror(errno));
    return PEER_EXIT_DDS;
  }
  return rc;
}
