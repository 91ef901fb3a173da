# The data link CSM -> LEM (issue 16 item 1, docs/csm-computer.md): the surface phase of
# two_computers.yaml with the CMC sending its CSM state vector to the LEM three times over the data
# link (program uplink_send, a V71 block of 117 characters at 10 characters a second), and the LGC's
# uplink program receiving it through UPRUPT. The radio changes one character of the second block
# (its sequence number's last digit, 2 -> 3, in all three copies): the LGC refuses that block on
# its checksum and counts it (summary.json lem_lgc.values.UPRJSUM); the first and third land.
name: cmc_uplink
description: the CMC uplinks its CSM state vector to the LGC three times; one block corrupted on the link and refused (issue 16)
seed: 1
duration_s: 60
sim:
  profile: r446
  lem:
    initial: on_surface
    site: {latitude_deg: 0.0, longitude_deg: 23.5, altitude_ft: 0.0}
  csm:
    initial: orbit
    orbit: {altitude_nm: 80.0, inclination_deg: 0.0, node_deg: 0.0, phase_deg: 0.0}
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, uplink]
    bus: {uplink: true}
csm:
  cmc:
    enabled: true
    programs: [uplink_send]
    bus: {uplink_tx: true}
    load: {from_scenario: true}
    uplink_send:
      loads:
        - {at_s: 5.0, load: csm_state}
        - {at_s: 20.0, load: csm_state}
        - {at_s: 35.0, load: csm_state}
data_link:
  faults:
    # Block 2 starts at stream word 117; its sequence word's last digit is word 117 + 5 + 2*6 + 4.
    - {kind: substitute, word: 138, key: 3}
