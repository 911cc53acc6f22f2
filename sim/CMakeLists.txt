# sim: filled in below
