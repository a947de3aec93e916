<!-- The built-in task: pick the cup from spot_a and place it on spot_b, past the wall. -->
<task name="demo">
  <sequence_star>
    <skill type="pick" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5"/>
    <skill type="place" Object="skiros:Product-9" Gripper="rparts:GripperEffector-5" PlacingLocation="skiros:TableSpot-7"/>
  </sequence_star>
</task>
