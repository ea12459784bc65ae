<?xml version="1.0"?>
<!--
  ase-hil MAVLink 2 dialect: the ground-station link (heartbeat, engage / pilot disengage,
  parameters, status) and, on hosts without CAN, the HIL sensor/command loop.
  Private message-ID range 44100-44199 and MAV_CMD range 44100-44199 (unused by common.xml
  and the public dialects shipped with pymavlink). Single source of truth: the C and Python
  codecs are generated from this file by `make generate`.
-->
<mavlink>
  <include>common.xml</include>
  <version>1</version>
  <dialect>44</dialect>
  <enums>
    <enum name="ASE_CTRL_MODE">
      <description>Mode of the reconfigurable adaptive (RAC) controller.</description>
      <entry value="0" name="ASE_CTRL_MODE_OFF"><description>Not armed; commands neutral.</description></entry>
      <entry value="1" name="ASE_CTRL_MODE_ARMED"><description>Armed; watching for switch-on.</description></entry>
      <entry value="2" name="ASE_CTRL_MODE_IDENTIFYING"><description>Switched on; MPE identifying, MMFR acting on the initial model.</description></entry>
      <entry value="3" name="ASE_CTRL_MODE_ACTIVE"><description>Identified; MMFR suppressing.</description></entry>
      <entry value="4" name="ASE_CTRL_MODE_LOGGED_OFF"><description>Plant stable; controller logged off, commands neutral.</description></entry>
      <entry value="5" name="ASE_CTRL_MODE_FAULT"><description>Input fault; adaptation frozen, commands faded to neutral.</description></entry>
    </enum>
    <enum name="ASE_ID_STATE">
      <description>State of modal parameter estimation (MPE).</description>
      <entry value="0" name="ASE_ID_STATE_NONE"/>
      <entry value="1" name="ASE_ID_STATE_INITIAL_MODEL"/>
      <entry value="2" name="ASE_ID_STATE_CONVERGING"/>
      <entry value="3" name="ASE_ID_STATE_CONVERGED"/>
      <entry value="4" name="ASE_ID_STATE_DIVERGED"><description>The loop made the wing worse: logged off, command faded, latched until the pilot engages.</description></entry>
      <entry value="5" name="ASE_ID_STATE_REFUSED"><description>The model gate: the design does not predict the open-loop window; nothing commanded, latched until the pilot engages.</description></entry>
    </enum>
    <enum name="ASE_PICK_SOURCE">
      <description>How the controller chose the design it flies (ASE_CTRL_STATUS.case_id) at its last switch-on.</description>
      <entry value="0" name="ASE_PICK_SOURCE_NONE"><description>No pick (yet): no model database, or block 5 still filling its window after the switch-on. The other pick fields mean nothing.</description></entry>
      <entry value="1" name="ASE_PICK_SOURCE_SIGNATURE"><description>Block 5: the design nearest the wing-tip signature, within the match threshold.</description></entry>
      <entry value="2" name="ASE_PICK_SOURCE_UNMATCHED"><description>Block 5 matched no design within the threshold (or had no signature): the design in hand kept.</description></entry>
      <entry value="3" name="ASE_PICK_SOURCE_PREDICTION"><description>The model gate's scan of the database: the best predictor of the open-loop window.</description></entry>
    </enum>
    <enum name="MAV_CMD">
      <entry value="44100" name="MAV_CMD_ASE_ENGAGE" hasLocation="false" isDestination="false">
        <description>Engage (arm) or pilot-disengage the ASE controller.</description>
        <param index="1" label="Engage" minValue="0" maxValue="1" increment="1">1: engage (arm, switch-on logic active); 0: pilot disengage (commands faded to neutral).</param>
        <param index="2">Reserved</param>
        <param index="3">Reserved</param>
        <param index="4">Reserved</param>
        <param index="5">Reserved</param>
        <param index="6">Reserved</param>
        <param index="7">Reserved</param>
      </entry>
    </enum>
  </enums>
  <messages>
    <message id="44100" name="ASE_HIL_SENSOR">
      <description>HIL sensor sample k of the plant's 80 Hz clock (the loop over MAVLink where no CAN exists).</description>
      <field type="uint64_t" name="time_usec" units="us">Plant time of the sample.</field>
      <field type="uint32_t" name="sample">Plant sample counter k.</field>
      <field type="float" name="tip_accel_le" units="g">Wing-tip accelerometer, leading edge.</field>
      <field type="float" name="tip_accel_te" units="g">Wing-tip accelerometer, trailing edge.</field>
      <field type="float" name="fus_roll" units="deg">Fuselage roll attitude sensor.</field>
      <field type="float" name="fus_yaw" units="deg">Fuselage yaw attitude sensor.</field>
      <field type="uint8_t" name="valid">Bit 0..3: LE, TE, roll, yaw valid.</field>
    </message>
    <message id="44101" name="ASE_HIL_COMMAND">
      <description>Surface position commands about trim, computed from sensor sample sample_echo.</description>
      <field type="uint32_t" name="sample_echo">Sample counter of the sensor sample the command was computed from.</field>
      <field type="float" name="ail" units="deg">Aileron command.</field>
      <field type="float" name="tef" units="deg">Trailing-edge flap command.</field>
      <field type="float" name="ilef" units="deg">Inboard leading-edge flap command.</field>
      <field type="float" name="olef" units="deg">Outboard leading-edge flap command.</field>
    </message>
    <message id="44102" name="ASE_CTRL_STATUS">
      <description>Controller status, once per control step.</description>
      <field type="uint32_t" name="sample">Sample counter of the last processed sensor sample.</field>
      <field type="uint8_t" name="mode" enum="ASE_CTRL_MODE">Controller mode.</field>
      <field type="uint8_t" name="id_state" enum="ASE_ID_STATE">Identification state.</field>
      <field type="uint8_t" name="case_id">Database case of the initial model.</field>
      <field type="float" name="id_error">Relative one-step MPE prediction error over the window (0..1).</field>
      <field type="float" name="step_time_us" units="us">Execution time of the last control step.</field>
      <field type="float" name="step_time_max_us" units="us">Maximum step execution time since start.</field>
      <field type="float" name="wakeup_error_us" units="us">Wake-up error of the last period (real-time mode).</field>
      <field type="uint32_t" name="deadline_misses">Control periods whose step ended after the next period began.</field>
      <field type="uint32_t" name="crc_errors">Frames dropped for a bad CRC.</field>
      <field type="uint32_t" name="counter_errors">Samples dropped as stale, repeated or skipped.</field>
      <field type="uint32_t" name="rx_errors">Frames dropped as malformed, wrong length, unknown or error frames.</field>
      <field type="uint32_t" name="sensor_timeouts">Periods without a fresh sensor sample.</field>
      <extensions/>
      <field type="uint8_t" name="pick_source" enum="ASE_PICK_SOURCE">How the design in use (case_id) was chosen at the last switch-on.</field>
      <field type="float" name="pick_distance">Weighted wing-tip signature distance of the design in use from the wing's signature at the last switch-on (block 5's residual); -1: none.</field>
      <field type="uint8_t" name="nearest_case_id">Database case nearest the wing's signature at the last switch-on, picked or not; 0: none.</field>
      <field type="float" name="nearest_distance">Its weighted signature distance: how far the wing is from the database; -1: none.</field>
      <field type="uint8_t" name="runner_up_case_id">The second nearest case; 0: none.</field>
      <field type="float" name="runner_up_distance">Its weighted signature distance; -1: none.</field>
    </message>
  </messages>
</mavlink>
