# `playmaker run --config config/competition.yaml`: the competition loop (DESIGN.md §7).
# The controller's own settings (field, team, robot model, stages, radio, loop rate) are in the
# file `controller` names; this file chooses the seams around it. Paths are relative to this file.
controller: playmaker.yaml

vision: ssl_vision            # ssl_vision | camera
ssl_vision:
  network:
    group: 224.5.23.2
    port: 10006               # SSL-Vision; grSim sends on 10020 (playmaker run --grsim)
    # This machine's IPv4 address on the vision network (`ip -4 addr`). "": the kernel's default
    # interface, which is often not the field network: a loud warning at start says so.
    interface: ""
    allowed_sources: []       # IPv4 addresses of the SSL-Vision host(s); []: any sender. Others
                              # are dropped, counted and reported once per sender.
    rejoin_after_s: 2.0       # no packet this long: leave and re-join the group (a re-plugged
                              # cable), at most once per interval; 0: never
  max_packets_per_poll: 512
camera: vision/vision.yaml    # used when vision: camera (devices, video files)

referee:
  game_controller:
    enabled: true
    network:
      group: 224.5.23.1
      port: 10003
      interface: ""           # as ssl_vision.network.interface, on the game controller's network
      allowed_sources: []     # IPv4 address(es) of the game-controller host; []: any sender
      rejoin_after_s: 2.0     # as for ssl_vision
    # Our name as the game controller has it: a message naming neither team so (another field's
    # game controller) is reported and ignored. Case and surrounding blanks do not count. "": any.
    team_name: ""
  serial:
    device: ""                # the legacy serial referee box, e.g. /dev/ttyS0; "": none
    baud: 9600
    reopen_interval_s: 1.0
  console: true               # referee commands typed on stdin (halt, stop, start, kickoff blue…)
  reload_on_halt: true        # a new HALT reloads the playbook and tactics (between games)

link: radio                   # radio (the `radio` section of playmaker.yaml) | grsim | none
grsim:
  address: 127.0.0.1
  port: 20011

weights_path: ../running.plb  # learned play weights, loaded at start, saved atomically
frame_log: ../logs/frame_log.jsonl  # one JSON line a frame; one file per run, named with its UTC start
seed: 1
