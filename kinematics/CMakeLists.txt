# kinematics: filled in below
