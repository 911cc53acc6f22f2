MODULE TestbedEGM
  !----------------------------------------------------------------------------------------------
  ! The testbed's EGM program for an IRB120 on an IRC5 (RobotWare 6 with option 689-1
  ! Externally Guided Motion). The PC (testbed run ... devices.arm.backend: abb) sets the three
  ! PERS variables below over Robot Web Services, resets the program pointer to main and starts
  ! RAPID; main then streams the arm in joint mode: the controller sends EgmRobot every
  ! egm_sample_ms to the UdpUc device "UCdevice" (the PC's address and UDP port, configured in
  ! Communication > Transmission Protocol) and follows the joint targets of the EgmSensor
  ! answers until the PC stops RAPID.
  !
  ! Names and meanings are mirrored in protocols/egm/testbed_rapid.h: change both together.
  ! README, "Run on a real IRB120", says how to load this module and configure the device.
  !----------------------------------------------------------------------------------------------

  ! EGM's sample rate in ms: how often the controller sends EgmRobot and takes a new target.
  ! A multiple of the 4 ms motion cycle (4 = 250 Hz); the PC sets it from control.rate_hz.
  PERS num egm_sample_ms := 4;
  ! Seconds without an EgmSensor before the controller gives up (event 41822, "No data from
  ! the UdpUc device") and RAPID stops: the robot's watchdog on the PC.
  PERS num egm_comm_timeout_s := 1;
  ! Convergence band of each joint, degrees: within it, EGM reports mciConvergenceMet.
  PERS num egm_convergence_deg := 0.5;

  ! The EGM session's identity and the band as EGM's type for it.
  VAR egmident egm_id;
  VAR egm_minmax egm_band := [-0.5, 0.5];

  PROC main()
    egm_band := [-egm_convergence_deg, egm_convergence_deg];

    ! A fresh EGM identity for this run (the controller has a few; EGMReset returns it).
    EGMGetId egm_id;

    ! Joint mode (\Joint) on the mechanical unit ROB_1 with the External Motion Interface
    ! configuration "default" (Motion > External Motion Interface Data: its defaults are fine
    ! for the IRB120) through the UdpUc device "UCdevice". \CommTimeout: egm_comm_timeout_s.
    EGMSetupUC ROB_1, egm_id, "default", "UCdevice" \Joint \CommTimeout:=egm_comm_timeout_s;

    ! Activate: positions are of tool0 in wobj0 (the flange in the base frame, what the PC's
    ! kinematics use), the convergence band on every joint (\J1..\J6), no extra low-pass filter
    ! on the targets beyond the PC's own (\LpFilter 20 Hz is the documented default; 0 would
    ! switch it off), EgmRobot every egm_sample_ms (\SampleRate), and at most 100 deg/s between
    ! the target's speed and the robot's before the controller limits it (\MaxSpeedDeviation).
    EGMActJoint egm_id \Tool:=tool0 \WObj:=wobj0 \J1:=egm_band \J2:=egm_band \J3:=egm_band
      \J4:=egm_band \J5:=egm_band \J6:=egm_band \LpFilter:=20 \SampleRate:=egm_sample_ms
      \MaxSpeedDeviation:=100;

    ! Run: all six joints follow the PC (\J1..\J6). EGM_STOP_HOLD: when the session ends the
    ! arm stops and holds. \CondTime: how long the convergence condition must last before EGM
    ! ends by itself; a very long one means it runs until the PC stops RAPID. \RampInTime
    ! 0.05 s: the first target is taken in smoothly. \PosCorrGain 1: position control with the
    ! speed references as feed-forward (0 would be pure speed control).
    EGMRunJoint egm_id, EGM_STOP_HOLD \J1 \J2 \J3 \J4 \J5 \J6 \CondTime:=2000000
      \RampInTime:=0.05 \PosCorrGain:=1;

    ! Ended by the condition time (not in practice): stop, hold, give the identity back.
    EGMStop egm_id, EGM_STOP_HOLD;
    EGMReset egm_id;

  ERROR
    ! The PC went quiet for egm_comm_timeout_s: tell the operator, free the identity, stop.
    IF ERRNO = ERR_UDPUC_COMM THEN
      TPWrite "TestbedEGM: no EgmSensor from the PC for " \Num:=egm_comm_timeout_s;
      TPWrite "TestbedEGM: the arm holds; start again from the PC";
    ENDIF
    EGMReset egm_id;
    EXIT;
  ENDPROC
ENDMODULE
