"""A domain is in use when a process on this host has bound a UDP port of its RTPS range (7400 + 250 d ...)."""
import socket

from rocket_bringup.domain_probe import RTPS_DG, RTPS_PB, domain_in_use


def test_a_bound_port_of_the_domain_range_marks_it_in_use():
    d = 230
    assert not domain_in_use(d)
    for offset in (10, RTPS_DG - 1):                     # participant 0's metatraffic unicast; the range's end
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.bind(("127.0.0.1", RTPS_PB + RTPS_DG * d + offset))
            assert domain_in_use(d) and not domain_in_use(d + 1) and not domain_in_use(d - 1)
    assert not domain_in_use(d)
