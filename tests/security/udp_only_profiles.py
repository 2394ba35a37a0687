#!/usr/bin/env python3
"""Writes a copy of a uavsim profiles file whose participants use UDPv4 only
(no shared-memory transport) and whose endpoints never use data-sharing, so
that every sample of a run crosses the loopback network and can be captured.

Usage: udp_only_profiles.py SRC_PROFILES DST_PROFILES
"""
import sys
import xml.etree.ElementTree as ET

NS = "http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"
TRANSPORT_ID = "uavsim_udp_only"


def q(tag):
    return "{%s}%s" % (NS, tag)


def sub(parent, tag, text=None):
    e = ET.SubElement(parent, q(tag))
    if text is not None:
        e.text = text
    return e


def main():
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    ET.register_namespace("", NS)
    tree = ET.parse(sys.argv[1])
    profiles = tree.getroot().find(q("profiles"))
    if profiles is None:
        sys.stderr.write("%s: no <profiles> element\n" % sys.argv[1])
        return 2

    # One <transport_descriptors> element only: reuse the file's if it has one.
    # Fast DDS needs them before the participants that name them.
    descriptors = profiles.find(q("transport_descriptors"))
    if descriptors is None:
        descriptors = ET.Element(q("transport_descriptors"))
    else:
        profiles.remove(descriptors)
    profiles.insert(0, descriptors)
    d = sub(descriptors, "transport_descriptor")
    sub(d, "transport_id", TRANSPORT_ID)
    sub(d, "type", "UDPv4")

    participants = profiles.findall(q("participant"))
    if not participants:
        sys.stderr.write("%s: no participant profile\n" % sys.argv[1])
        return 2
    for p in participants:
        rtps = p.find(q("rtps"))
        if rtps is None:
            rtps = sub(p, "rtps")
        if rtps.find(q("userTransports")) is not None:
            continue  # already UDP only (the multi-host profiles)
        user = sub(rtps, "userTransports")
        sub(user, "transport_id", TRANSPORT_ID)
        sub(rtps, "useBuiltinTransports", "false")

    endpoints = profiles.findall(q("data_writer")) + profiles.findall(q("data_reader"))
    for e in endpoints:
        qos = e.find(q("qos"))
        if qos is None:
            qos = sub(e, "qos")
        ds = sub(qos, "data_sharing")
        sub(ds, "kind", "OFF")

    tree.write(sys.argv[2], encoding="UTF-8", xml_declaration=True)
    print("udp-only profiles: %d participant, %d endpoint profiles -> %s"
          % (len(participants), len(endpoints), sys.argv[2]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
