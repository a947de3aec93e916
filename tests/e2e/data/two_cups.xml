<!-- Two objects one after the other: the cup from spot_a to spot_b, then the mug onto spot_a, emptied by the first. -->
<task name="two_cups">
  <sequence_star>
    <skill type="pick_and_place" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5" Target="skiros:TableSpot-7"/>
    <skill type="pick_and_place" Object="skiros:Product-16" Gripper="rparts:GripperEffector-5" Target="skiros:TableSpot-6"/>
  </sequence_star>
</task>
