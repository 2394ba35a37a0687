state_hash: "c1dd80d1589bfae"
