#!/usr/bin/env python3
"""Plays FlightGear's side of --native-fdm=socket,in,...,udp for the tests.

Binds 127.0.0.1:PORT, receives COUNT datagrams and unpacks each with Python's struct from
the field list of FlightGear's FGNetFDM version 24 as FlightGear 2020.3 declares it
(src/Network/net_fdm.hxx, branch release/2020.3), network byte order, so the offsets come
from the field types, not from our encoder. Writes the last packet's fields and every
packet's size to OUT.json.

    fgnetfdm_listen.py PORT COUNT OUT.json
"""
import json
import socket
import struct
import sys

FIELDS = (
    [("version", "I"), ("padding", "I"), ("longitude", "d"), ("latitude", "d"), ("altitude", "d")]
    + [(n, "f") for n in ("agl", "phi", "theta", "psi", "alpha", "beta", "phidot", "thetadot", "psidot", "vcas",
                          "climb_rate", "v_north", "v_east", "v_down", "v_body_u", "v_body_v", "v_body_w",
                          "A_X_pilot", "A_Y_pilot", "A_Z_pilot", "stall_warning", "slip_deg")]
    + [("num_engines", "I")] + [("eng_state%d" % i, "I") for i in range(4)]
    + [("%s%d" % (n, i), "f") for n in ("rpm", "fuel_flow", "fuel_px", "egt", "cht", "mp_osi", "tit", "oil_temp",
                                         "oil_px") for i in range(4)]
    + [("num_tanks", "I")] + [("fuel_quantity%d" % i, "f") for i in range(4)]
    + [("num_wheels", "I")] + [("wow%d" % i, "I") for i in range(3)]
    + [("%s%d" % (n, i), "f") for n in ("gear_pos", "gear_steer", "gear_compression") for i in range(3)]
    + [("cur_time", "I"), ("warp", "i"), ("visibility", "f")]
    + [(n, "f") for n in ("elevator", "elevator_trim_tab", "left_flap", "right_flap", "left_aileron",
                          "right_aileron", "rudder", "nose_wheel", "speedbrake", "spoilers")]
)
FORMAT = ">" + "".join(t for _, t in FIELDS)


def main():
    port, count, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    assert struct.calcsize(FORMAT) == 408, struct.calcsize(FORMAT)
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", port))
    s.settimeout(60)
    sizes, last = [], None
    for _ in range(count):
        data, _ = s.recvfrom(2048)
        sizes.append(len(data))
        if len(data) == 408:
            last = dict(zip((n for n, _ in FIELDS), struct.unpack(FORMAT, data)))
    with open(out, "w") as f:
        json.dump({"count": len(sizes), "all_408": all(n == 408 for n in sizes), "last": last,
                   "format_size": struct.calcsize(FORMAT)}, f, indent=1)


if __name__ == "__main__":
    main()
