<!-- The cup to spot_b and back onto spot_a, which the first pick emptied: its grasp poses move with it. -->
<task name="there_and_back">
  <sequence_star>
    <skill type="pick_and_place" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5" Target="skiros:TableSpot-7"/>
    <skill type="pick_and_place" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5" Target="skiros:TableSpot-6"/>
  </sequence_star>
</task>
