<!DOCTYPE periporo [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;">]>
<periporo dimension="2">&b;</periporo>
