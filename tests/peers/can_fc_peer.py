#!/usr/bin/env python3
"""An independent CAN peer in the flight controller's seat.

python-can's slcan interface (the host side of a USB-CAN dongle; Debian python3-can) on the
pseudo-terminal can_adapter offers, and canmatrix (Debian python3-canmatrix) reading our DBC:
it decodes every frame the adapter sends and answers each sample (its SimSync frame) with the
command frames canmatrix encodes, CmdStatus last with the sample's time (lockstep).

    can_fc_peer.py TTY DBC SAMPLES OUT.json

Commands: rotor i collective 2 + i deg, tilt 2 i deg, surface k (k + 1) deg, 100 rad/s, armed.
"""
import decimal
import json
import sys
import time

import can
import canmatrix
import canmatrix.formats


def main():
    tty, dbc, samples, out = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
    db = canmatrix.formats.loadp_flat(dbc)
    for _ in range(100):  # the adapter creates the pty when it starts
        try:
            bus = can.Bus(interface="slcan", channel=tty, bitrate=500000, sleep_after_open=0)
            break
        except Exception:  # noqa: BLE001 - not there yet
            time.sleep(0.1)
    else:
        sys.exit("can_fc_peer: cannot open " + tty)
    commands = {}
    for i in range(6):
        commands["collective_deg_%d" % i] = 2.0 + i
        commands["tilt_deg_%d" % i] = 2.0 * i
    for k in range(4):
        commands["surface_deg_%d" % k] = k + 1.0
    commands["rotor_speed_radps"] = 100.0
    commands["armed"] = 1
    cmd_frames = [f for f in db.frames if f.transmitters == ["FC"]]
    cmd_frames.sort(key=lambda f: f.name == "CmdStatus")  # the status frame last
    result = {"counts": {}, "unknown": [], "wrong_length": 0, "last": {}, "sync_times_us": [], "answered": 0}
    deadline = time.time() + 120
    while result["answered"] < samples and time.time() < deadline:
        msg = bus.recv(timeout=1.0)
        if msg is None:
            continue
        frame = db.frame_by_id(canmatrix.ArbitrationId(msg.arbitration_id, extended=msg.is_extended_id))
        if frame is None:
            result["unknown"].append(msg.arbitration_id)
            continue
        if len(msg.data) != frame.size:
            result["wrong_length"] += 1
            continue
        decoded = {name: float(sig.phys_value) for name, sig in frame.decode(bytearray(msg.data)).items()}
        result["counts"][frame.name] = result["counts"].get(frame.name, 0) + 1
        result["last"].update(decoded)
        if frame.name == "SimSync":
            t = int(decoded["sample_time_us"])
            result["sync_times_us"].append(t)
            values = dict(commands, answered_time_us=t)
            for f in cmd_frames:
                # canmatrix packs raw values: physical -> raw by the signal's factor and offset
                payload = f.encode({s.name: s.phys2raw(decimal.Decimal(repr(values[s.name]))) for s in f.signals})
                bus.send(can.Message(arbitration_id=f.arbitration_id.id, is_extended_id=False, data=payload))
            result["answered"] += 1
    bus.shutdown()
    with open(out, "w") as f:
        json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
