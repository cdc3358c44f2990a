# The naive opponent for Divisions A and B (plays/naive.plb in field lengths): one attack, one
# defense, for every situation. The division playbooks are measured against it.
robots 6-11

1	naive_shoot
1	naive_block
