duration_s: 10
name: a
duration_s: 20
