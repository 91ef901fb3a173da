sequence: [{t_s: 1, action: stage}, {t_s: 2, vehicle: csm, action: attitude, q_body_to_mci: [1, 0, 0, 0]}]
log: {event_channels: [".*_CMD", "LEM_(IMU|CDU)"]}
